<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdPainterlyRendering" class="tfdPainterlyRendering" label="TFD Painterly Rendering">
      <Documentation short_help="a painting of an image with brush strokes that follow a tensor field" long_help="a painting of an image with brush strokes that follow a tensor field">
Paper 1, VII and paper 2, V-B: layered strokes after Hertzmann 1998, coarse to fine, each layer placing strokes where the painting differs most from the image blurred to its brush; stroke colours from the image, directions from the field&#x27;s major eigenvector, strokes bent by the field&#x27;s curvature (default) or traced along it, ending where the colour changes; an anti-aliased rendering and Hertzmann&#x27;s paint-texture emboss (PainterlyRendering.h). Input port 0: the image, a 2D vtkImageData with point scalars of 1, 3 or 4 components (the active scalars unless SetInputArrayToProcess(0, ...) names others; values 0..255, or 0..65535 for 16-bit images). Port 1: the tensor field on the same grid (the active point tensors, docs/arrays.md, unless SetInputArrayToProcess(1, ...) names others): as tfdImageEdgeField, tfdCombinedTensorField or tfdDesignField on the image&#x27;s resolution give it. Port 2 (optional): a region image (RegionId, as tfdStrokeSegmentation gives it); its background (label 0) then takes only the coarsest layer&#x27;s strokes. Output port 0: the painting, the image&#x27;s geometry with unsigned char RGB point scalars &quot;Painting&quot;. Port 1: the strokes as polylines with the cell arrays Width, Color and Layer (tfdBrushStrokePolyData.h), in drawing order: RenderStrokes of them gives the painting again.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The reference image: a 2D image with point scalars of 1, 3 or 4 components (grey levels 0..255).</Documentation>
      </InputProperty>
      <InputProperty name="Field" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The tensor field the strokes follow, on the image&#x27;s grid.</Documentation>
      </InputProperty>
      <InputProperty name="Regions" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>Optional: the regions (TFD Stroke Segmentation, output 0).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bent"/>
          <Entry value="1" text="Traced"/>
        </EnumerationDomain>
        <Documentation>How strokes follow the field. Default BENT.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Layers" command="SetLayers" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>Number of layers, coarse to fine, each brush half the one before. Default 3.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CoarseRadius" command="SetCoarseRadius" number_of_elements="1" default_values="0.016">
        <DoubleRangeDomain name="range" min="1e-4" max="1.0"/>
        <Documentation>The coarsest brush radius as a fraction of the image&#x27;s larger side. Default 0.016.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>The seed of the stroke order; the same seed gives the same painting. Default 1.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Emboss" command="SetEmboss" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Light the paint&#x27;s relief (Hertzmann&#x27;s emboss). Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1" default_values="12.0">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>Mean colour distance (0..255 RGB) in a cell that earns a stroke. Default 12.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxLength" command="SetMaxLength" number_of_elements="1" default_values="10.0">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>A stroke&#x27;s longest centre line, in brush radii. Default 10.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
