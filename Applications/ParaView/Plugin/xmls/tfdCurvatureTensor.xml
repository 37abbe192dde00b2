<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdCurvatureTensor" class="tfdCurvatureTensor" label="TFD Curvature Tensor">
      <Documentation short_help="The curvature tensor of a triangle surface, as a surface tensor field." long_help="The curvature tensor of a triangle surface, as a surface tensor field.">
Per vertex, the shape operator of the surface estimated after Rusinkiewicz (2004): a least-squares fit of the second fundamental form per triangle from its normals&#x27; changes, averaged at each vertex over its triangles with Voronoi areas (docs/surfaces.md). With normals facing out of a closed surface (triangles counterclockwise seen from outside), convex parts have positive curvature; the major eigenvector is the direction of the larger principal curvature k1 (around a cylinder), the minor one that of k2 (along its axis). Input: a vtkPolyData of triangles in 3D (checked: manifold, consistently oriented, no zero-area triangles). Output: the input with the surface field contract (docs/arrays.md): Tensors, Normals, MajorEigenvector, MinorEigenvector, Anisotropy (k1 - k2), and PrincipalCurvatures (2 components: k1, k2). Bad input is an error with an empty output.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed or open triangle surface in 3D.</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
