<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdSeparatrices" class="tfdSeparatrices" label="TFD Separatrices">
      <Documentation short_help="separatrices leaving the degenerate points of a planar tensor field" long_help="separatrices leaving the degenerate points of a planar tensor field">
Separatrices leave every point with hyperbolic sectors and no elliptic ones: wedges, trisectors, saddles and negative higher-order points. A wedge&#x27;s or trisector&#x27;s directions are the roots of the cubic of the local linear field (trisectors have three, wedges one or three); a saddle&#x27;s or higher-order point&#x27;s are where the eigenvector is radial on a circle four edge lengths around it (a point of index i has 2 - 2i per family; docs/topology.md). Each is traced along the major and/or minor eigenvector field with fourth-order Runge-Kutta until it leaves the domain, reaches another degenerate point, reaches MaximumLength, closes on itself or runs into a cycle. Port 0: the tensor field (2D vtkImageData or planar triangle vtkPolyData with point tensors). Port 1 (optional): its degenerate points, as tfdDegeneratePoints writes them (the &quot;Type&quot; array is required); without it they are found here as tfdDegeneratePoints finds them, with MergeClusters and MergeRadius (tfdTopologyAlgorithm&#x27;s, the same properties as tfdDegeneratePoints&#x27;; ignored when input 1 is connected), so that the separatrices leave the points tfdDegeneratePoints reports with the same settings. Output: polylines with cell arrays SeedPointId (the degenerate point&#x27;s index), Family (0 major, 1 minor), Termination (int) and TerminationName.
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
      <InputProperty name="DegeneratePoints" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional: the degenerate points to trace from (TFD Degenerate Points of the same field); without it the filter finds them itself.</Documentation>
        <Hints><Optional/></Hints>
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
      <IntVectorProperty name="TraceMajor" command="SetTraceMajor" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace major (default on) and minor (default on) separatrices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TraceMinor" command="SetTraceMinor" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace major (default on) and minor (default on) separatrices.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepSize" command="SetStepSize" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="1e-3" max="10.0"/>
        <Documentation>Runge-Kutta step in typical edge lengths (default 0.25); maximum length in the field&#x27;s units (default 0: four times the domain&#x27;s diagonal); distance, in edge lengths, at which another degenerate point ends a separatrix (default 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength" command="SetMaximumLength" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1e+299"/>
        <Documentation>Runge-Kutta step in typical edge lengths (default 0.25); maximum length in the field&#x27;s units (default 0: four times the domain&#x27;s diagonal); distance, in edge lengths, at which another degenerate point ends a separatrix (default 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StopRadius" command="SetStopRadius" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>Runge-Kutta step in typical edge lengths (default 0.25); maximum length in the field&#x27;s units (default 0: four times the domain&#x27;s diagonal); distance, in edge lengths, at which another degenerate point ends a separatrix (default 1).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
