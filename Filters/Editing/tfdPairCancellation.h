/**
 * @class   tfdPairCancellation
 * @brief   removes two degenerate points of opposite index, and nothing else
 *
 * Paper 1, section VI-B3. The points are given by their ids in tfdDegeneratePoints' output for
 * the input field (default, merged clusters), or by positions (the nearest points are taken).
 * The field is refilled inside a region around the pair (docs/editing.md) so that exactly the
 * pair disappears; everything outside the region is copied unchanged. A pair that cannot be
 * cancelled (same-sign indices, another point too near, no region within the bound) is an
 * error and the output is empty. Other points stay, exactly or, where the region has to grow
 * past them to meet the field smoothly, within a small fraction of their cell.
 *
 * On a surface field the same edit runs on a geodesic polar chart around the pair and is
 * checked on the surface's own piecewise-linear field (docs/editing.md).
 */
#ifndef tfdPairCancellation_h
#define tfdPairCancellation_h

#include "tfdFieldEdit.h"
#include "tfdFiltersEditingModule.h" // for export macro

class TFDFILTERSEDITING_EXPORT tfdPairCancellation : public tfdFieldEdit
{
public:
  static tfdPairCancellation* New();
  vtkTypeMacro(tfdPairCancellation, tfdFieldEdit);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The pair by degenerate point ids (default -1, -1: unset). */
  vtkSetVector2Macro(PointIds, int);
  vtkGetVector2Macro(PointIds, int);
  ///@}

  ///@{
  /** Or by positions: the points nearest (x1, y1) and (x2, y2). Used when the ids are unset. */
  void SetPositions(double x1, double y1, double x2, double y2);
  /** On a surface: the points nearest (x1, y1, z1) and (x2, y2, z2). */
  void SetSurfacePositions(double x1, double y1, double z1, double x2, double y2, double z2);
  ///@}

  /** The ids of the cancelled points in the input's degenerate points, after an update. */
  vtkGetVector2Macro(CancelledIds, int);

  ///@{
  /**
   * The least radius of the region the edit changes, in the field's units (default 0: as small
   * as a smooth edit allows). Negative is an error.
   */
  vtkSetMacro(MinimumRadius, double);
  vtkGetMacro(MinimumRadius, double);
  ///@}

  /** How many of the field's points the last update changed. */
  vtkGetMacro(ChangedPoints, vtkIdType);

protected:
  tfdPairCancellation() = default;
  ~tfdPairCancellation() override = default;

  std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) override;
  std::string EditSurface(const tfd::SurfaceTransport& transport, const tfd::PolarMapper& mapper,
    const std::vector<std::int64_t>& region, bool whole, tfd::SurfaceField& field) override;

  int PointIds[2] = { -1, -1 };
  double Positions[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }; ///< x1, y1, x2, y2 (or z1, z2 after)
  bool UsePositions = false;
  int CancelledIds[2] = { -1, -1 };

  double MinimumRadius = 0.0;
  vtkIdType ChangedPoints = 0;

private:
  tfdPairCancellation(const tfdPairCancellation&) = delete;
  void operator=(const tfdPairCancellation&) = delete;
};

#endif
