/**
 * @class   tfdMatrixAction
 * @brief   rotates or reflects the tensor values of a field, everywhere or inside a region
 *
 * Paper 1, section VI-B1: T -> M^T T M. SetActionToRotate turns every eigenvector by Angle
 * (radians, counterclockwise): indices are kept and a node becomes a focus, then a center.
 * SetActionToReflect mirrors the eigenvectors in the line at Angle / 2: indices are negated. Neither
 * moves a degenerate point. Without a region polygon the whole field is edited.
 *
 * On a surface the reflection's line is given relative to an axis carried by parallel transport
 * along the geodesics from one point (SetReflectionAxisPoint, SetReflectionAxisDirection;
 * docs/editing.md). As in the plane, the action is w -> e^{2 i Angle} conj(w), which mirrors the
 * eigenvectors in the line at Angle / 2 from the axis.
 */
#ifndef tfdMatrixAction_h
#define tfdMatrixAction_h

#include "tfdFieldEdit.h"
#include "tfdFiltersEditingModule.h" // for export macro

class TFDFILTERSEDITING_EXPORT tfdMatrixAction : public tfdFieldEdit
{
public:
  static tfdMatrixAction* New();
  vtkTypeMacro(tfdMatrixAction, tfdFieldEdit);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Actions
  {
    ROTATE = 0,
    REFLECT = 1
  };
  ///@{
  /** Rotate (default) or reflect. */
  vtkSetClampMacro(Action, int, ROTATE, REFLECT);
  vtkGetMacro(Action, int);
  void SetActionToRotate() { this->SetAction(ROTATE); }
  void SetActionToReflect() { this->SetAction(REFLECT); }
  ///@}

  ///@{
  /** The angle in radians. Default 0. */
  vtkSetMacro(Angle, double);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /**
   * On a surface: where the reflection's axis is given (a point near the surface) and its
   * direction there (projected onto the tangent plane). Default: unset: the region's vertex
   * nearest its centre, and the x axis (the y axis where x is within 25 degrees of the normal).
   */
  void SetReflectionAxisPoint(double x, double y, double z);
  void SetReflectionAxisDirection(double x, double y, double z);
  void UnsetReflectionAxis();
  ///@}

protected:
  tfdMatrixAction() = default;
  ~tfdMatrixAction() override = default;

  std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) override;
  std::string EditSurface(const tfd::SurfaceTransport& transport, const tfd::PolarMapper& mapper,
    const std::vector<std::int64_t>& region, bool whole, tfd::SurfaceField& field) override;

  int Action = ROTATE;
  double Angle = 0.0;
  bool HasAxisPoint = false, HasAxisDirection = false;
  double AxisPoint[3] = { 0.0, 0.0, 0.0 };
  double AxisDirection[3] = { 1.0, 0.0, 0.0 };

private:
  tfdMatrixAction(const tfdMatrixAction&) = delete;
  void operator=(const tfdMatrixAction&) = delete;
};

#endif
