<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdPairCancellation" class="tfdPairCancellation" label="TFD Pair Cancellation">
      <Documentation short_help="removes two degenerate points of opposite index, and nothing else" long_help="removes two degenerate points of opposite index, and nothing else">
Paper 1, section VI-B3. The points are given by their ids in tfdDegeneratePoints&#x27; output for the input field (default, merged clusters), or by positions (the nearest points are taken). The field is refilled inside a region around the pair (docs/editing.md) so that exactly the pair disappears; everything outside the region is copied unchanged. A pair that cannot be cancelled (same-sign indices, another point too near, no region within the bound) is an error and the output is empty. Other points stay, exactly or, where the region has to grow past them to meet the field smoothly, within a small fraction of their cell.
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
      <IntVectorProperty name="PointIds" command="SetPointIds" number_of_elements="2" default_values="-1 -1">
        <Documentation>The pair by degenerate point ids (default -1, -1: unset).</Documentation>
      </IntVectorProperty>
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
