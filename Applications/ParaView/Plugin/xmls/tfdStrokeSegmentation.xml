<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="tfdStrokeSegmentation" class="tfdStrokeSegmentation" label="TFD Stroke Segmentation">
      <Documentation short_help="regions, boundaries and line-singularity splines from strokes on an image (paper 2, IV-A)" long_help="regions, boundaries and line-singularity splines from strokes on an image (paper 2, IV-A)">
Each stroke selects the region of the reference image within geodesic distance Tau of it (eq. 1-2: path length plus Gamma times the grey levels crossed, on the Sobel gradient of the bilateral-filtered grey image); strokes are segmented in order, a new region covering an earlier one it overlaps by at least CoverFraction of that region. Every region&#x27;s boundary is cut at key points (sharpness maxima, at least every KeyPointSpacing points) into cubic splines, boundaries shared by two regions are unified, and each spline carries the continuity of its two sides (default inward continuous, outward discontinuous; on a shared boundary, outward is the neighbour&#x27;s inward). docs/strokes.md describes what it computes, docs/internals/strokes.md how. Inputs: port 0, the reference image (2D vtkImageData as VTK&#x27;s readers give it, point scalars of 1, 3 or 4 components in grey levels 0..255; the active scalars unless SetInputArrayToProcess(0, ...) names others). Port 1 (optional), the strokes: vtkPolyData polylines in the image&#x27;s world coordinates, cell order = stroke order. Without port 1 the strokes come from StrokesFileName (which may also change splines&#x27; continuity), or, in C++, from SetStrokes. Outputs: - 0: vtkImageData with the input&#x27;s geometry and the int point array RegionId (active scalars): 0 outside every region, k inside region k. - 1: vtkPolyData of the splines, one polyline each sampled about once per pixel of length, with cell arrays RegionId, SplineId (index along its region&#x27;s boundary), InwardContinuous and OutwardContinuous (0/1), Type (0 dual, 1 single, 2 separatrix), TypeName, Coefficients (8 doubles a0x a0y a1x a1y a2x a2y a3x a3y, pixel frame: x right, y down, (0, 0) the top-left pixel centre), NeighbourRegion and NeighbourSpline (the same piece on a shared boundary, 0 and -1 elsewhere). - 2: vtkPolyData of the boundaries: one vertex cell per key point, then one closed polyline per region (cell array RegionId for both), and the point array KeyPoint (1 at key points). - 3: vtkPolyData of the strokes segmented (from whichever source), polylines in the image&#x27;s world coordinates with the cell array RegionId (the region holding most of each stroke). It is what the field filters&#x27; strokes port reads: connecting it there gives them the strokes of a strokes file, so a pipeline builds the field `tfd strokes` writes. Bad input (no strokes, a stroke outside the image, a 3D or empty image, other scalars, Tau &lt;= 0, an unreadable or malformed strokes file, a spline change naming a spline that does not exist) is reported with vtkErrorMacro and leaves the outputs empty.
      </Documentation>
      <OutputPort name="Regions" index="0"/>
      <OutputPort name="Splines" index="1"/>
      <OutputPort name="Boundaries" index="2"/>
      <OutputPort name="Strokes" index="3"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>The reference image: a 2D image with point scalars of 1, 3 or 4 components (grey levels 0..255).</Documentation>
      </InputProperty>
      <InputProperty name="Strokes" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional: the strokes as polylines in the image&#x27;s world coordinates (TFD strokes reader); without them, StrokesFileName.</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <StringVectorProperty name="Scalars" command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The image scalars. Default: the active scalars.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="StrokesFileName" command="SetStrokesFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>A strokes file (JSON, docs/strokes.md) used when port 1 is not connected; its &quot;splines&quot; entries change the continuity of the splines made, also when port 1 gives the strokes. Default none (nullptr or &quot;&quot;). A file that cannot be read or is malformed is a vtkErrorMacro naming the file and the JSON path, and leaves every output empty.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tau" command="SetTau" number_of_elements="1" default_values="60.0">
        <Documentation>Region threshold on the geodesic distance (pixels + Gamma x grey levels). Default 60.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gamma" command="SetGamma" number_of_elements="1" default_values="1.0">
        <Documentation>Geodesic factor gamma of eq. 2 (weight of the image gradient). Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BilateralDiameter" command="SetBilateralDiameter" number_of_elements="1" default_values="5">
        <Documentation>Bilateral filter applied to the grey image first: neighbourhood diameter in pixels (default 5; 0 turns it off), range sigma in grey levels (default 20), spatial sigma in pixels (default 3).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BilateralSigmaColor" command="SetBilateralSigmaColor" number_of_elements="1" default_values="20.0">
        <Documentation>Bilateral filter applied to the grey image first: neighbourhood diameter in pixels (default 5; 0 turns it off), range sigma in grey levels (default 20), spatial sigma in pixels (default 3).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BilateralSigmaSpace" command="SetBilateralSigmaSpace" number_of_elements="1" default_values="3.0">
        <Documentation>Bilateral filter applied to the grey image first: neighbourhood diameter in pixels (default 5; 0 turns it off), range sigma in grey levels (default 20), spatial sigma in pixels (default 3).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoverFraction" command="SetCoverFraction" number_of_elements="1" default_values="0.5">
        <Documentation>A new region covers an earlier one where it overlaps at least this fraction of the earlier region&#x27;s pixels; otherwise it keeps out of it. Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GapWidth" command="SetGapWidth" number_of_elements="1" default_values="2">
        <Documentation>Gaps between two regions up to this many pixels on each side are closed. Default 2.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SharpnessOffset" command="SetSharpnessOffset" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Key points: sharpness compares each boundary point with the points SharpnessOffset before and after it (default 10); a key point at least every KeyPointSpacing points (default 30).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeyPointSpacing" command="SetKeyPointSpacing" number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="2" max="100000"/>
        <Documentation>Key points: sharpness compares each boundary point with the points SharpnessOffset before and after it (default 10); a key point at least every KeyPointSpacing points (default 30).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TFD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
