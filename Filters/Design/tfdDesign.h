/**
 * @class   tfdDesign
 * @brief   a tensor field design: a domain, a default decay and design elements
 *
 * tfdDesign holds the recipe that tfdDesignField samples (paper 1, section VI-A): regular
 * elements (a direction and a magnitude at a point, eq. 5), singular elements (wedge, trisector,
 * node, center, saddle, eq. 6) and elements of any order N with a full-rank matrix. Every element
 * has a center, a rotation (radians, counterclockwise, turning the element's pattern about its
 * center), a scale and an optional decay of its own.
 *
 * A design is read from and written to design files (docs/design-files.md) or built element by
 * element. Errors are reported with vtkErrorMacro and kept in GetLastError(), and a failed read
 * leaves the design as it was.
 *
 * Several filters may share one design; changing it marks it modified, which re-executes them.
 *
 * @sa tfdDesignField
 */
#ifndef tfdDesign_h
#define tfdDesign_h

#include "tfdFiltersDesignModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

namespace tfd
{
struct Design;
}

class TFDFILTERSDESIGN_EXPORT tfdDesign : public vtkObject
{
public:
  static tfdDesign* New();
  vtkTypeMacro(tfdDesign, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Read a design file, or a design document held in a string. Return true on success; on
   * failure the design is unchanged and GetLastError() says what was wrong, with its JSON path.
   */
  bool ReadFile(const char* fileName);
  bool ReadString(const char* json);
  ///@}

  /**
   * Write the design atomically (a temporary file renamed over the target). Return true on
   * success.
   */
  bool WriteFile(const char* fileName);

  /**
   * The design as a design-file document.
   */
  std::string WriteString() const;

  /**
   * Replace the design with the embedded default design (the one `tfd demo` uses).
   */
  void LoadDefault();

  /**
   * The message of the last failed call, empty if the last call succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /**
   * The sampling domain used when tfdDesignField generates its own image: bounds
   * (xmin, xmax, ymin, ymax), default (-1, 1, -1, 1), and resolution (points along x and y,
   * each >= 2), default (256, 256). Invalid values are refused with an error.
   */
  void SetBounds(double xmin, double xmax, double ymin, double ymax);
  void GetBounds(double bounds[4]) const;
  void SetResolution(int nx, int ny);
  void GetResolution(int resolution[2]) const;
  ///@}

  ///@{
  /**
   * Default decay d of the weight exp(-d |p - p0|^2) for elements that set none. Default 1.
   * Must be >= 0.
   */
  void SetDecay(double decay);
  double GetDecay() const;
  ///@}

  ///@{
  /**
   * How the elements' basis fields combine: "sum" (paper 1's plain sum, the default) or
   * "exact", where every singular element's centre is a degenerate point of its own index and
   * type (docs/design-elements.md). SetCombine reports an unknown name and keeps the old one.
   */
  void SetCombine(const char* combine);
  const char* GetCombine() const;
  ///@}

  ///@{
  /**
   * Add an element: type is one of "wedge", "trisector", "node", "center", "saddle",
   * "regular", "order". Return its index, or -1 (with an error) for an unknown type.
   * The element starts with rotation 0, scale 1, the design's decay, direction (1, 0) and
   * magnitude 1 (regular), order 1 and the identity matrix (order).
   */
  int AddElement(const char* type, double x, double y);
  int AddRegularElement(double x, double y, double dx, double dy, double magnitude);
  int AddOrderElement(double x, double y, int order, double a, double b, double c, double d);
  ///@}

  ///@{
  /**
   * Change element i (0-based). Out-of-range indices and values that make the element invalid
   * (zero direction, singular matrix, order outside 1..64, negative decay, NaN) are refused
   * with an error and leave the element unchanged.
   */
  void SetElementCenter(int i, double x, double y);
  void SetElementRotation(int i, double radians);
  void SetElementScale(int i, double scale);
  void SetElementDecay(int i, double decay);
  void UseDesignDecay(int i);
  void SetElementTwist(int i, double radians);
  void SetElementDirection(int i, double dx, double dy);
  void SetElementMagnitude(int i, double magnitude);
  void SetElementOrder(int i, int order);
  void SetElementMatrix(int i, double a, double b, double c, double d);
  void RemoveElement(int i);
  void RemoveAllElements();
  ///@}

  ///@{
  /**
   * Inspect the elements.
   */
  int GetNumberOfElements() const;
  const char* GetElementType(int i) const;
  void GetElementCenter(int i, double center[2]) const;
  double GetElementRotation(int i) const;
  double GetElementScale(int i) const;
  /** The tensor index the element asks for: +-N/2 for singular elements, 0 for regular. */
  double GetElementIndex(int i) const;
  /** Sum of all element indices. */
  double GetTotalIndex() const;
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * The design itself, for C++ callers that use tfd's core directly.
   */
  const tfd::Design& GetDesign() const;
  void SetDesign(const tfd::Design& design);
  ///@}
#endif

protected:
  tfdDesign();
  ~tfdDesign() override;

private:
  tfdDesign(const tfdDesign&) = delete;
  void operator=(const tfdDesign&) = delete;

  template <typename Edit>
  void EditElement(int i, const char* what, Edit edit);
  // Runs action; a tfd::Error becomes a failure with its message.
  template <typename Action>
  bool Attempt(Action action, bool modifies);
  bool Fail(const std::string& message);

  std::unique_ptr<tfd::Design> Design;
  std::string LastError;
};

#endif
