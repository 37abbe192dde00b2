<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="tfdStrokesReader" class="tfdStrokesReader" label="TFD Strokes File">
      <Documentation short_help="reads a strokes file (.json, docs/strokes.md) into polylines" long_help="reads a strokes file (.json, docs/strokes.md) into polylines">
The strokes a user drew over a reference image, in drawing order, one polyline each (cell order = stroke order), in the world coordinates of that image as VTK&#x27;s image readers give it: origin 0, spacing 1, row 0 at the bottom, so a stroke at pixel row r lies at y = ImageHeight - 1 - r. Connected to tfdStrokeSegmentation&#x27;s strokes port (or the field filters&#x27;) on that image, the strokes are the file&#x27;s. The file&#x27;s spline changes are not read here: tfdStrokeSegmentation&#x27;s StrokesFileName applies those. ParaView&#x27;s File &gt; Open uses this reader for strokes files. An unreadable or malformed file is an error naming the JSON path, with an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The strokes file to read. Default: none (an error when the pipeline runs).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ImageHeight" command="SetImageHeight" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1048576"/>
        <Documentation>The height in pixels of the image the strokes were drawn on. Default 0: unknown, read as 1 (the top-left pixel centre at the origin, y = -row).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="TFD strokes file"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
