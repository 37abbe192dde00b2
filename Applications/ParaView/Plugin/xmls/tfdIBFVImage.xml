<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdIBFVImage" class="tfdIBFVImage" label="TFD IBFV Image">
      <Documentation short_help="IBFV picture of a planar tensor field as a vtkImageData (CPU reference)" long_help="IBFV picture of a planar tensor field as a vtkImageData (CPU reference)">
Renders the dense, animated texture of paper 1, section V: noise advected along the two sign-resolved vector fields of the major (or minor) eigenvector field, V_x and V_y (eq. 3-4), blended as I = I_x cos^2 theta + I_y sin^2 theta (the algorithm is in Filters/Core/IBFV.h). The picture covers the input&#x27;s bounds with Size[0] x Size[1] pixels; it is the same for the same input, parameters, seed and frame, on any machine and with any number of threads. Input: a 2D vtkImageData or planar triangle vtkPolyData with point tensors (the active ones by default, 9 or 6 components), linear in each triangle as everywhere in TFD. Output: a vtkImageData of Size[0] x Size[1] points, one per pixel centre, with the point scalars &quot;IBFV&quot;: unsigned char grey (1 component), or RGB (3 components) multiplied by the colour of the anisotropy through the LookupTable when ColorByAnisotropy is on. Pixels outside a mesh are 0. Frame f is the picture after WarmUpFrames + f frames. Asking for a later frame with nothing else changed continues the running simulation instead of starting again, so stepping Frame by one animates at the simulation&#x27;s speed. A field without tensors, bad tensors or geometry, or parameters out of range are errors with an empty output. Progress is reported and AbortExecute honoured between frames.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="9"/>
        <Documentation>The tensor field: a 2D image or a triangle mesh with point tensors (9 components).</Documentation>
      </InputProperty>
      <StringVectorProperty name="Tensors" command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point tensor array to read. Default: the active tensors.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Size" command="SetSize" number_of_elements="2" default_values="512 512">
        <Documentation>Picture size in pixels (width, height), each in [2, 16384]. Default 512 x 512. The picture spans the input&#x27;s bounds, so pixels are square only when Size has the bounds&#x27; aspect ratio.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoiseResolution" command="SetNoiseResolution" number_of_elements="1" default_values="64">
        <Documentation>Noise patterns: NoiseResolution texels per side (default 64), tiled over the picture with NoiseCellSize pixels per texel (default 2), NumberOfPatterns patterns in one cycle of the animation (default 32), drawn from Seed (default 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoiseCellSize" command="SetNoiseCellSize" number_of_elements="1" default_values="2">
        <Documentation>Noise patterns: NoiseResolution texels per side (default 64), tiled over the picture with NoiseCellSize pixels per texel (default 2), NumberOfPatterns patterns in one cycle of the animation (default 32), drawn from Seed (default 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfPatterns" command="SetNumberOfPatterns" number_of_elements="1" default_values="32">
        <Documentation>Noise patterns: NoiseResolution texels per side (default 64), tiled over the picture with NoiseCellSize pixels per texel (default 2), NumberOfPatterns patterns in one cycle of the animation (default 32), drawn from Seed (default 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Noise patterns: NoiseResolution texels per side (default 64), tiled over the picture with NoiseCellSize pixels per texel (default 2), NumberOfPatterns patterns in one cycle of the animation (default 32), drawn from Seed (default 1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AdvectionStep" command="SetAdvectionStep" number_of_elements="1" default_values="2.0">
        <Documentation>Advection: each step moves the images AdvectionStep pixels along the field (default 2) and blends in BlendAlpha of fresh noise (default 0.1), so streaks are about AdvectionStep / BlendAlpha pixels long. StepsPerFrame steps make a frame (default 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BlendAlpha" command="SetBlendAlpha" number_of_elements="1" default_values="0.1">
        <Documentation>Advection: each step moves the images AdvectionStep pixels along the field (default 2) and blends in BlendAlpha of fresh noise (default 0.1), so streaks are about AdvectionStep / BlendAlpha pixels long. StepsPerFrame steps make a frame (default 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepsPerFrame" command="SetStepsPerFrame" number_of_elements="1" default_values="1">
        <Documentation>Advection: each step moves the images AdvectionStep pixels along the field (default 2) and blends in BlendAlpha of fresh noise (default 0.1), so streaks are about AdvectionStep / BlendAlpha pixels long. StepsPerFrame steps make a frame (default 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WarmUpFrames" command="SetWarmUpFrames" number_of_elements="1" default_values="50">
        <Documentation>Frames run before frame 0, so the streaks have formed. Default 50.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Frame" command="SetFrame" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The frame to produce, counted after the warm-up. Default 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinorField" command="SetMinorField" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Follow the minor eigenvector instead of the major one. Default off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Contrast" command="SetContrast" number_of_elements="1" default_values="2.0">
        <Documentation>Contrast stretch about mid-grey: value = 1/2 + Contrast (I - 1/2), clamped. Default 2.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ColorByAnisotropy" command="SetColorByAnisotropy" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Colour overlay: multiply the texture by the colour of the anisotropy (major minus minor eigenvalue) through LookupTable (default none: a grey-to-white ramp over the anisotropy&#x27;s range is used). Default off.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
