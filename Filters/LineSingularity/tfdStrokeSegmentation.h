/**
 * @class   tfdStrokeSegmentation
 * @brief   regions, boundaries and line-singularity splines from strokes on an image (paper 2, IV-A)
 *
 * Each stroke selects the region of the reference image within geodesic distance Tau of it
 * (eq. 1-2: path length plus Gamma times the grey levels crossed, on the Sobel gradient of the
 * bilateral-filtered grey image); strokes are segmented in order, a new region covering an
 * earlier one it overlaps by at least CoverFraction of that region. Every region's boundary is
 * cut at key points (sharpness maxima, at least every KeyPointSpacing points) into cubic
 * splines, boundaries shared by two regions are unified, and each spline carries the
 * continuity of its two sides (default inward continuous, outward discontinuous; on a shared
 * boundary, outward is the neighbour's inward). docs/strokes.md describes what it computes,
 * docs/internals/strokes.md how.
 *
 * Inputs: port 0, the reference image (2D vtkImageData as VTK's readers give it, point scalars
 * of 1, 3 or 4 components in grey levels 0..255; the active scalars unless
 * SetInputArrayToProcess(0, ...) names others). Port 1 (optional), the strokes: vtkPolyData
 * polylines in the image's world coordinates, cell order = stroke order. Without port 1 the
 * strokes come from StrokesFileName (which may also change splines' continuity), or, in C++,
 * from SetStrokes.
 *
 * Outputs:
 *  - 0: vtkImageData with the input's geometry and the int point array RegionId (active
 *    scalars): 0 outside every region, k inside region k.
 *  - 1: vtkPolyData of the splines, one polyline each sampled about once per pixel of length,
 *    with cell arrays RegionId, SplineId (index along its region's boundary), InwardContinuous
 *    and OutwardContinuous (0/1), Type (0 dual, 1 single, 2 separatrix), TypeName,
 *    Coefficients (8 doubles a0x a0y a1x a1y a2x a2y a3x a3y, pixel frame: x right, y down,
 *    (0, 0) the top-left pixel centre), NeighbourRegion and NeighbourSpline (the same piece on
 *    a shared boundary, 0 and -1 elsewhere).
 *  - 2: vtkPolyData of the boundaries: one vertex cell per key point, then one closed polyline
 *    per region (cell array RegionId for both), and the point array KeyPoint (1 at key points).
 *  - 3: vtkPolyData of the strokes segmented (from whichever source), polylines in the image's
 *    world coordinates with the cell array RegionId (the region holding most of each stroke).
 *    It is what the field filters' strokes port reads: connecting it there gives them the
 *    strokes of a strokes file, so a pipeline builds the field `tfd strokes` writes.
 *
 * Bad input (no strokes, a stroke outside the image, a 3D or empty image, other scalars,
 * Tau <= 0, an unreadable or malformed strokes file, a spline change naming a spline that does
 * not exist) is reported with vtkErrorMacro and leaves the outputs empty.
 */
#ifndef tfdStrokeSegmentation_h
#define tfdStrokeSegmentation_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkAlgorithmOutput;
class vtkImageData;
class vtkPolyData;

namespace tfd
{
struct Segmentation;
struct Stroke;
struct SplineContinuityChange;
}

class TFDFILTERSLINESINGULARITY_EXPORT tfdStrokeSegmentation : public vtkAlgorithm
{
public:
  static tfdStrokeSegmentation* New();
  vtkTypeMacro(tfdStrokeSegmentation, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The reference image (port 0) and the strokes polydata (port 1). */
  void SetImageConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetStrokesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetImageData(vtkImageData* image);
  void SetStrokesData(vtkPolyData* strokes);
  ///@}

  ///@{
  /**
   * The outputs: region image (0), splines (1), boundaries with key points (2), the strokes
   * with their regions (3).
   */
  vtkImageData* GetRegionOutput();
  vtkPolyData* GetSplineOutput();
  vtkPolyData* GetBoundaryOutput();
  vtkPolyData* GetStrokeOutput();
  ///@}

  ///@{
  /**
   * A strokes file (JSON, docs/strokes.md) used when port 1 is not connected; its "splines"
   * entries change the continuity of the splines made, also when port 1 gives the strokes.
   * Default none (nullptr or ""). A file that cannot be read or is malformed is a
   * vtkErrorMacro naming the file and the JSON path, and leaves every output empty.
   */
  vtkSetStringMacro(StrokesFileName);
  vtkGetStringMacro(StrokesFileName);
  ///@}

  ///@{
  /** Region threshold on the geodesic distance (pixels + Gamma x grey levels). Default 60. */
  vtkSetMacro(Tau, double);
  vtkGetMacro(Tau, double);
  ///@}

  ///@{
  /** Geodesic factor gamma of eq. 2 (weight of the image gradient). Default 1. */
  vtkSetMacro(Gamma, double);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /**
   * Bilateral filter applied to the grey image first: neighbourhood diameter in pixels
   * (default 5; 0 turns it off), range sigma in grey levels (default 20), spatial sigma in
   * pixels (default 3).
   */
  vtkSetMacro(BilateralDiameter, int);
  vtkGetMacro(BilateralDiameter, int);
  vtkSetMacro(BilateralSigmaColor, double);
  vtkGetMacro(BilateralSigmaColor, double);
  vtkSetMacro(BilateralSigmaSpace, double);
  vtkGetMacro(BilateralSigmaSpace, double);
  ///@}

  ///@{
  /**
   * A new region covers an earlier one where it overlaps at least this fraction of the earlier
   * region's pixels; otherwise it keeps out of it. Default 0.5.
   */
  vtkSetMacro(CoverFraction, double);
  vtkGetMacro(CoverFraction, double);
  ///@}

  ///@{
  /** Gaps between two regions up to this many pixels on each side are closed. Default 2. */
  vtkSetMacro(GapWidth, int);
  vtkGetMacro(GapWidth, int);
  ///@}

  ///@{
  /**
   * Key points: sharpness compares each boundary point with the points SharpnessOffset before
   * and after it (default 10); a key point at least every KeyPointSpacing points (default 30).
   */
  vtkSetClampMacro(SharpnessOffset, int, 1, 1000);
  vtkGetMacro(SharpnessOffset, int);
  vtkSetClampMacro(KeyPointSpacing, int, 2, 100000);
  vtkGetMacro(KeyPointSpacing, int);
  ///@}

#ifndef __VTK_WRAP__
  /// C++ only: strokes in the pixel frame, used when neither port 1 nor a file gives them.
  void SetStrokes(const std::vector<tfd::Stroke>& strokes);
  /// C++ only: continuity changes applied after the file's (if any).
  void SetSplineChanges(const std::vector<tfd::SplineContinuityChange>& changes);
  /// C++ only: the core result of the last execution (pixel frame).
  const tfd::Segmentation& GetSegmentation() const;
#endif

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  tfdStrokeSegmentation();
  ~tfdStrokeSegmentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  char* StrokesFileName = nullptr;
  double Tau = 60.0;
  double Gamma = 1.0;
  int BilateralDiameter = 5;
  double BilateralSigmaColor = 20.0;
  double BilateralSigmaSpace = 3.0;
  double CoverFraction = 0.5;
  int GapWidth = 2;
  int SharpnessOffset = 10;
  int KeyPointSpacing = 30;

private:
  tfdStrokeSegmentation(const tfdStrokeSegmentation&) = delete;
  void operator=(const tfdStrokeSegmentation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
