<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdMatrixAction" class="tfdMatrixAction" label="TFD Matrix Action">
      <Documentation short_help="rotates or reflects the tensor values of a field, everywhere or inside a region" long_help="rotates or reflects the tensor values of a field, everywhere or inside a region">
Paper 1, section VI-B1: T -&gt; M^T T M. SetActionToRotate turns every eigenvector by Angle (radians, counterclockwise): indices are kept and a node becomes a focus, then a center. SetActionToReflect mirrors the eigenvectors in the line at Angle: indices are negated. Neither moves a degenerate point. Without a region polygon the whole field is edited.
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
      <IntVectorProperty name="Action" command="SetAction" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Rotate"/>
          <Entry value="1" text="Reflect"/>
        </EnumerationDomain>
        <Documentation>Rotate (default) or reflect.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Angle" command="SetAngle" number_of_elements="1" default_values="0.0">
        <Documentation>The angle in radians. Default 0.</Documentation>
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
