<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdDegeneratePoints" class="tfdDegeneratePoints" label="TFD Degenerate Points">
      <Documentation short_help="degenerate points of a planar or surface tensor field, with tensor index and type" long_help="degenerate points of a planar or surface tensor field, with tensor index and type">
Finds every isolated degenerate point of the piecewise-linear tensor field (linear in each triangle; an image cell is two triangles split along its lower-left to upper-right diagonal), computes its tensor index and classifies it (paper 1, sections II and VI-A): wedge (+1/2), trisector (-1/2), node, center, focus (+1), saddle (-1), higher-positive and higher-negative (|index| &gt;= 3/2), and &quot;region&quot; for a connected set of triangles where the field vanishes. A point exactly on an edge or vertex is reported once (docs/topology.md gives the rule). By default clusters of first-order points closer than MergeRadius are merged into one point whose index is the winding of the field around the cluster: the piecewise-linear image of a node, center, saddle or order-N element is such a cluster. MergeClusters off reports every first-order point. Both properties, and the reading of the input, come from tfdTopologyAlgorithm, shared with tfdSeparatrices and tfdHyperstreamlines. Input: a 2D vtkImageData or planar triangle vtkPolyData with point tensors (the active ones by default; 9 or 6 components), or a surface: a triangle vtkPolyData in 3D with world-space tangent tensors, whose points&#x27; indices sum to its Euler characteristic where it is closed (a merged point&#x27;s index is then the sum of its triangles&#x27;). Output: vtkPolyData vertices with point arrays TensorIndex (double), Type (int: 0 wedge, 1 trisector, 2 node, 3 center, 4 focus, 5 saddle, 6 higher-positive, 7 higher-negative, 8 region), TypeName (string), CellId (the input cell it lies in), Members (first-order points merged into it) and ElementId: where the input&#x27;s field data holds the design&#x27;s ElementCenter and ElementIndex (tfdDesignField writes them), the design element whose centre the point is (the point of the element&#x27;s index nearest its centre, within the merge radius), and -1 for a point the elements&#x27; combination induced (or for every point of a field that names no elements).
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
      <IntVectorProperty name="MergeClusters" command="SetMergeClusters" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Merge clusters of nearby first-order points into higher-order points. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeRadius" command="SetMergeRadius" number_of_elements="1" default_values="3.0">
        <DoubleRangeDomain name="range" min="2.5" max="1000.0"/>
        <Documentation>Merge radius in typical edge lengths (grid spacing, or the median edge of a mesh). Default 3; values below 2.5 are raised to 2.5 (the winding is taken two triangle rings around a cluster, which must stay inside the radius).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SkipRegionBoundaries" command="SetSkipRegionBoundaries" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Where the field has the point array RegionId (the stroke-field filters write it), the field is designed region by region and is discontinuous across their boundaries, the line singularities, by design: a triangle whose corners lie in different regions is then not searched, since its zero would be the interpolation&#x27;s between two fields. Default on.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
