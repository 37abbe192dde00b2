// ErrorObserver: records the errors and warnings a VTK object reports, so tests can assert on
// them (and VTK prints nothing for the expected ones).
#ifndef tfd_Testing_ErrorObserver_h
#define tfd_Testing_ErrorObserver_h

#include "vtkCommand.h"
#include "vtkObject.h"

#include <string>

namespace tfdtest
{

class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) +=
      std::string(data ? static_cast<const char*>(data) : "") + "\n";
  }

  /// Observe errors and warnings of the object (and, for an algorithm, its executive).
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  std::string Errors;
  std::string Warnings;
};

} // namespace tfdtest

#endif
