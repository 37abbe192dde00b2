<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="tfdDesignReader" class="tfdDesignReader" label="TFD Design File">
      <Documentation short_help="reads a design file (.json) and samples its field: tfdDesignField with a file name" long_help="reads a design file (.json) and samples its field: tfdDesignField with a file name">
The reader ParaView&#x27;s File &gt; Open uses for TFD&#x27;s design files (docs/design-files.md, and docs/paraview.md): it reads FileName into its own tfdDesign each time the pipeline asks for information, overrides the design&#x27;s grid with Resolution where that is set, and then is a tfdDesignField source in every respect (pieces and ghost levels in distributed runs included; its optional input is left unconnected). An unreadable or malformed file is an error naming the JSON path, with an empty output.
      </Documentation>
      <DoubleVectorProperty name="CutoffTolerance" command="SetCutoffTolerance" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1e+299"/>
        <Documentation>Decay cut-off tolerance: basis terms are skipped where they are certainly below this magnitude, so each output tensor&#x27;s deviator is within (number of elements) * tolerance of the full sum. Default 0 (only terms below 1e-300 are skipped).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The design file to read. Default: none (an error when the pipeline runs).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="2" default_values="0 0">
        <Documentation>The grid to sample on, in points along x and y, instead of the design&#x27;s own; 0 0 (the default) keeps the design&#x27;s. Each at least 2 where set.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfPoints" command="SetMaximumNumberOfPoints"
        number_of_elements="1" default_values="67108864" panel_visibility="advanced">
        <Documentation>The largest grid the reader samples, in points (a guard against absurd resolutions). Default 8192 * 8192; raise it for larger fields (a distributed run counts the whole grid).</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="TFD design file"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
