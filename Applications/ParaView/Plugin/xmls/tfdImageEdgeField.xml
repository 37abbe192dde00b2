<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdImageEdgeField" class="tfdImageEdgeField" label="TFD Image Edge Field">
      <Documentation short_help="paper 1&#x27;s image edge field: tensor-based (TIEF) or vector-based (VIEF)" long_help="paper 1&#x27;s image edge field: tensor-based (TIEF) or vector-based (VIEF)">
Paper 1, section III: the edge direction is perpendicular to the image gradient where the gradient is strong (at least StrongFraction of its largest magnitude, Gaussian derivatives of standard deviation Sigma on the grey image), and is propagated into the weak-gradient pixels by the discrete harmonic fill (RegionSmoothing). TIEF fills the tensor whose minor eigenvector is along the gradient; VIEF fills the gradient turned by pi/2 and gives it as a tensor, so its opposite vectors cancel between the walls of a shape (see ImageEdgeField.h). Input: a 2D vtkImageData with point scalars of 1, 3 or 4 components (the active scalars unless SetInputArrayToProcess(0, ...) names others). Output: the image&#x27;s geometry with the tensor field contract (Tensors, MajorEigenvector along the edges, MinorEigenvector, Anisotropy), Strong (1 where the gradient fixed the value, else 0) and, for VIEF, EdgeVector (the filled vectors).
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
      <StringVectorProperty name="Scalars" command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The image scalars. Default: the active scalars.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Kind" command="SetKind" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tensor"/>
          <Entry value="1" text="Vector"/>
        </EnumerationDomain>
        <Documentation>TIEF (tensor, default) or VIEF (vector).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Sigma" command="SetSigma" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="100.0"/>
        <Documentation>Standard deviation in pixels of the Gaussian derivative filters. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>The integration scale of the gradient&#x27;s structure tensor, a fraction of the image&#x27;s larger side. Default 0.02 (12 pixels for 600 x 400): a pixel is strong where the averaged tensor&#x27;s coherence is at least Confidence, with the contrast floor Contrast (ImageEdgeField.h). 0: the paper&#x27;s per-pixel gradient, strong from StrongFraction of the largest magnitude on.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Confidence" command="SetConfidence" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>The integration scale of the gradient&#x27;s structure tensor, a fraction of the image&#x27;s larger side. Default 0.02 (12 pixels for 600 x 400): a pixel is strong where the averaged tensor&#x27;s coherence is at least Confidence, with the contrast floor Contrast (ImageEdgeField.h). 0: the paper&#x27;s per-pixel gradient, strong from StrongFraction of the largest magnitude on.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Contrast" command="SetContrast" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>The integration scale of the gradient&#x27;s structure tensor, a fraction of the image&#x27;s larger side. Default 0.02 (12 pixels for 600 x 400): a pixel is strong where the averaged tensor&#x27;s coherence is at least Confidence, with the contrast floor Contrast (ImageEdgeField.h). 0: the paper&#x27;s per-pixel gradient, strong from StrongFraction of the largest magnitude on.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StrongFraction" command="SetStrongFraction" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="1e-6" max="1.0"/>
        <Documentation>Without a Scale, a gradient is strong from this fraction of the largest magnitude on. Default 0.2.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>0: exact harmonic fill (default); n &gt; 0: n Gauss-Seidel sweeps.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
