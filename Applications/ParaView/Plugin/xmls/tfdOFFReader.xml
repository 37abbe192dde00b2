<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="tfdOFFReader" class="tfdOFFReader" label="TFD OFF Mesh">
      <Documentation short_help="Reads a triangle mesh in the Object File Format (OFF) of CGAL&#x27;s data set." long_help="Reads a triangle mesh in the Object File Format (OFF) of CGAL&#x27;s data set.">
The vertices&#x27; coordinates and the triangles; colours and normals in the file are skipped. A file that cannot be read, a face that is not a triangle or an id out of range is an error naming the file and the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The OFF file to read (a triangle mesh; polygons with more corners are an error).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF triangle mesh"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
