<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdPointMovement" class="tfdPointMovement" label="TFD Point Movement">
      <Documentation short_help="moves one degenerate point to a target, and nothing else" long_help="moves one degenerate point to a target, and nothing else">
Paper 1, section VI-B3. The point is given by its id in tfdDegeneratePoints&#x27; output for the input field (default, merged clusters), or by a position (the nearest point is taken). The field is refilled inside a region around the point and the target (docs/editing.md) so that exactly one degenerate point of the same index sits at the target and no other appears or moves (by more than a small fraction of its cell, where the region has to grow past it to meet the field smoothly). An impossible move is an error and the output is empty.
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
      <IntVectorProperty name="PointId" command="SetPointId" number_of_elements="1" default_values="-1">
        <Documentation>The point by degenerate point id (default -1: unset).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Target" command="SetTarget" number_of_elements="2" default_values="0.0 0.0">
        <Documentation>Where the point goes. Default (0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRadius" command="SetMinimumRadius" number_of_elements="1" default_values="0.0">
        <Documentation>The least radius of the region the edit changes, in the field&#x27;s units (default 0: as small as a smooth edit allows). Negative is an error.</Documentation>
      </DoubleVectorProperty>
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
