<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdRegionSmoothing" class="tfdRegionSmoothing" label="TFD Region Smoothing">
      <Documentation short_help="Laplacian smoothing of a tensor field inside a region, the outside held fixed" long_help="Laplacian smoothing of a tensor field inside a region, the outside held fixed">
Paper 1, section VI-B2: every tensor component is smoothed at the points of the region (a polygon, point ids or cell ids; see tfdFieldEdit) while all other values (on and outside the region&#x27;s boundary) stay exactly as they were. Iterations 0 (the default) gives the harmonic fill (on images multigrid conjugate gradients, on meshes Eigen&#x27;s sparse LDL^T), n &gt; 0 that many Gauss-Seidel sweeps. Weights: cotangent (default; the 5-point Laplacian on images) or uniform over mesh edges. A region is required.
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
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>0: exact harmonic fill (default); n &gt; 0: n Gauss-Seidel sweeps.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weights" command="SetWeights" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cotangent"/>
          <Entry value="1" text="Uniform"/>
        </EnumerationDomain>
        <Documentation>Laplacian weights: cotangent (default) or uniform.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Region" command="AddRegionPoint" clean_command="RemoveAllRegionPoints"
        repeat_command="1" number_of_elements_per_command="2" use_index="0" number_of_elements="0">
        <Documentation>The region polygon, x y per vertex (closed implicitly). Default: none (everywhere, for the edits that allow it).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
