<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdUserTensorField" class="tfdUserTensorField" label="TFD User Tensor Field">
      <Documentation short_help="the user tensor field T_U of stroke design (paper 2, IV-B, eq. 5)" long_help="the user tensor field T_U of stroke design (paper 2, IV-B, eq. 5)">
Each region&#x27;s strokes (port 3, required) resampled at unit spacing, their tangents v_j = (p_{j+3} - p_{j-3}) / 2, and per pixel the average of the tensors of the perpendiculars of the 5 nearest stroke points weighted by exp(-|x - p_j| / 5), with the weight w_U = 1 - d_U / d_U^max (array UserWeight). Output turned by 90 degrees: the major eigenvector runs along the strokes. Ports and output as in tfdStrokeFieldAlgorithm.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>The reference image: a 2D image with point scalars of 1, 3 or 4 components (grey levels 0..255).</Documentation>
      </InputProperty>
      <InputProperty name="Regions" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The regions (TFD Stroke Segmentation, output 0).</Documentation>
      </InputProperty>
      <InputProperty name="Splines" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The line-singularity splines (TFD Stroke Segmentation, output 1).</Documentation>
      </InputProperty>
      <InputProperty name="Strokes" command="SetInputConnection" port_index="3">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The strokes (TFD Stroke Segmentation, output 3), for the fields that follow them.</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <StringVectorProperty name="Scalars" command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The image scalars. Default: the active scalars.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ColorSigma" command="SetColorSigma" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="100.0"/>
        <Documentation>Standard deviation in pixels of the colour field&#x27;s Gaussian derivative filters. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ColorScale" command="SetColorScale" number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>The colour field&#x27;s integration scale: the standard deviation of the Gaussian that averages its structure tensor, as a fraction of the image&#x27;s larger side. Default 0.02 (12 pixels for 600 x 400); 0 leaves the tensor per pixel, as paper 2 prints it, with the confidence e_1 / e_1^max.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ColorContrast" command="SetColorContrast" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>With an integration scale, the colour confidence is the coherence (e_1 - e_2) / (e_1 + e_2 + ColorContrast * mean(e_1 + e_2)): pixels much less contrasted than the image&#x27;s average count for little. Default 0.1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContinuityBand" command="SetContinuityBand" number_of_elements="1" default_values="6.0">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>Width in pixels of the band near counting lines over which the user and colour weights fade in, so that continuous sides are exactly tangent. Default 6; 0 gives eq. 3 as printed.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
