/**
 * @class   tfdMatrixAction
 * @brief   rotates or reflects the tensor values of a field, everywhere or inside a region
 *
 * Paper 1, section VI-B1: T -> M^T T M. SetActionToRotate turns every eigenvector by Angle
 * (radians, counterclockwise): indices are kept and a node becomes a focus, then a center.
 * SetActionToReflect mirrors the eigenvectors in the line at Angle: indices are negated. Neither
 * moves a degenerate point. Without a region polygon the whole field is edited.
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

protected:
  tfdMatrixAction() = default;
  ~tfdMatrixAction() override = default;

  std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) override;

  int Action = ROTATE;
  double Angle = 0.0;

private:
  tfdMatrixAction(const tfdMatrixAction&) = delete;
  void operator=(const tfdMatrixAction&) = delete;
};

#endif
