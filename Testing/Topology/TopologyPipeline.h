// TopologyPipeline: the pipelines the topology tests and benchmarks build the same way, design ->
// field -> degenerate points (-> separatrices).
#ifndef tfd_Testing_TopologyPipeline_h
#define tfd_Testing_TopologyPipeline_h

#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdSeparatrices.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace tfdtest
{

// Every first-order point (MergeClusters off) of design sampled on mesh's points, updated. The
// field is the points filter's input (GetInputDataObject(0, 0)).
inline vtkSmartPointer<tfdDegeneratePoints> UnmergedPointsOnMesh(
  tfdDesign* design, vtkPolyData* mesh)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->SetInputData(mesh);
  auto points = vtkSmartPointer<tfdDegeneratePoints>::New();
  points->SetInputConnection(field->GetOutputPort());
  points->MergeClustersOff();
  points->Update();
  return points;
}

// The interactive pipeline, updated: design's field on its grid, its degenerate points and the
// separatrices leaving them (the points connected to input 1). The field and the points are the
// separatrices' inputs 0 and 1 (GetInputAlgorithm(0, 0) and (1, 0)).
inline vtkSmartPointer<tfdSeparatrices> SeparatricesOfDesign(tfdDesign* design)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  auto separatrices = vtkSmartPointer<tfdSeparatrices>::New();
  separatrices->SetInputConnection(field->GetOutputPort());
  separatrices->SetDegeneratePointsConnection(points->GetOutputPort());
  separatrices->Update();
  return separatrices;
}

} // namespace tfdtest

#endif
