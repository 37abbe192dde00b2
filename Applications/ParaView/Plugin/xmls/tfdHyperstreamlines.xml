<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdHyperstreamlines" class="tfdHyperstreamlines" label="TFD Hyperstreamlines">
      <Documentation short_help="hyperstreamlines of a planar tensor field, from seeds or evenly spaced" long_help="hyperstreamlines of a planar tensor field, from seeds or evenly spaced">
Traces curves tangent to the major or minor eigenvector field, in both directions from each seed (the halves joined into one polyline), resolving the eigenvectors&#x27; sign ambiguity step by step. Seeds are the points of input 1, or, with SetSeedingToEvenlySpaced, chosen so that the lines are about Separation apart and cover the domain (after Jobard and Lefer). Lines stop at the domain boundary, near a degenerate point (found internally as tfdDegeneratePoints finds them, with MergeClusters and MergeRadius), at MaximumLength, when they close on themselves or run into a cycle, and, evenly spaced, when they come closer than Separation / 2 to another line. Output: polylines with cell arrays SeedPointId (-1 for evenly spaced seeds), Family, Termination and TerminationName (the forward end) and TerminationBackward.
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
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Optional: the seed points (Seeding = Seeds).</Documentation>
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
      <IntVectorProperty name="Seeding" command="SetSeeding" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Seeds"/>
          <Entry value="1" text="EvenlySpaced"/>
        </EnumerationDomain>
        <Documentation>Where lines start: the seed points of input 1 (default) or evenly spaced.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Family" command="SetFamily" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1"/>
        <Documentation>0: major eigenvector field (default), 1: minor.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Separation" command="SetSeparation" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1e+299"/>
        <Documentation>Distance between evenly spaced lines, in the field&#x27;s units (default 0: 1/30 of the domain&#x27;s diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepSize" command="SetStepSize" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="1e-3" max="10.0"/>
        <Documentation>Runge-Kutta step in typical edge lengths (default 0.25); maximum length of each half, in the field&#x27;s units (default 0: four times the domain&#x27;s diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength" command="SetMaximumLength" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1e+299"/>
        <Documentation>Runge-Kutta step in typical edge lengths (default 0.25); maximum length of each half, in the field&#x27;s units (default 0: four times the domain&#x27;s diagonal).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StopAtDegeneratePoints" command="SetStopAtDegeneratePoints" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Stop lines near degenerate points (default on), found with MergeClusters and MergeRadius.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
