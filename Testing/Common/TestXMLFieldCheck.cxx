// tfd::XMLFieldProblem: files VTK's writers make pass, whatever their encoding and however well
// they compress; files that declare what VTK's readers would loop on or allocate without bound
// are refused with the reason.
#include "tfdXMLFieldCheck.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace
{
// An n x n image of zero tensors: the best a compressor can do.
std::string ImageFile(int n, int mode)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, 1);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("Tensors");
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(image->GetNumberOfPoints());
  tensors->Fill(0.0);
  image->GetPointData()->SetTensors(tensors);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetDataMode(mode);
  writer->WriteToOutputStringOn();
  writer->Write();
  return writer->GetOutputString();
}

std::string PolyFile()
{
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  poly->SetPoints(points);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(poly);
  writer->SetDataModeToAscii();
  writer->WriteToOutputStringOn();
  writer->Write();
  return writer->GetOutputString();
}

std::string Problem(const std::string& text)
{
  std::istringstream in(text);
  return tfd::XMLFieldProblem(in);
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}
} // namespace

TEST(XMLFieldCheck, PassesWhatVTKWritesInEveryMode)
{
  for (int mode : { vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended })
  {
    const std::string text = ImageFile(64, mode);
    EXPECT_EQ(Problem(text), "") << "mode " << mode;
  }
  EXPECT_EQ(Problem(PolyFile()), "");
}

TEST(XMLFieldCheck, PassesAFieldThatCompressesAsFarAsZlibCan)
{
  // 1024 x 1024 x 9 zero doubles, 72 MiB: above the minimum budget, so the file passes by the
  // expansion it is allowed, in a file some 400 times smaller (base64 of zlib).
  static_assert((72LL << 20) > tfd::XMLFieldMinimumBudget, "the test must exceed the minimum");
  const std::string text = ImageFile(1024, vtkXMLWriter::Appended);
  ASSERT_LT(static_cast<long long>(text.size()) * 400, 72LL << 20) << "compressed less than before";
  EXPECT_EQ(Problem(text), "");
  vtkNew<vtkXMLImageDataReader> reader; // and it is what the check said: a readable file
  reader->ReadFromInputStringOn();
  reader->SetInputString(text);
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 1024 * 1024);
}

TEST(XMLFieldCheck, RefusesComponentCountsTheReaderCannotTake)
{
  const std::string text = ImageFile(4, vtkXMLWriter::Ascii);
  for (const char* count : { "0", "-3", "1025", "x9", "31111111111111111111111111111111" })
  {
    const std::string problem =
      Problem(Replace(text, "NumberOfComponents=\"9\"", std::string("NumberOfComponents=\"") + count + "\""));
    EXPECT_NE(problem.find("NumberOfComponents"), std::string::npos) << count << ": " << problem;
  }
}

TEST(XMLFieldCheck, RefusesCountsBeyondWhatTheFileCouldHold)
{
  const std::string poly = PolyFile();
  EXPECT_NE(Problem(Replace(poly, "NumberOfPoints=\"2\"", "NumberOfPoints=\"9000000000\"")).find(
              "NumberOfPoints"),
    std::string::npos);
  EXPECT_NE(Problem(Replace(poly, "NumberOfPoints=\"2\"", "NumberOfPoints=\"99999999999999999999999\""))
              .find("NumberOfPoints"),
    std::string::npos);
  EXPECT_NE(Problem(Replace(poly, "NumberOfPolys=\"0\"", "NumberOfPolys=\"-1\"")).find("NumberOfPolys"),
    std::string::npos);
  // 5000 x 5000 points of nine doubles: 1.8 GB declared by a file of a few hundred bytes.
  std::string image = ImageFile(4, vtkXMLWriter::Ascii);
  image = Replace(image, "WholeExtent=\"0 3 0 3 0 0\"", "WholeExtent=\"0 4999 0 4999 0 0\"");
  image = Replace(image, "Extent=\"0 3 0 3 0 0\"", "Extent=\"0 4999 0 4999 0 0\"");
  EXPECT_NE(Problem(image).find("declare more values"), std::string::npos) << Problem(image);
  // An extent whose product overflows 64 bits.
  image = Replace(image, "WholeExtent=\"0 4999 0 4999 0 0\"",
    "WholeExtent=\"-2147483647 2147483647 -2147483647 2147483647 -2147483647 2147483647\"");
  image = Replace(image, "Extent=\"0 4999 0 4999 0 0\"",
    "Extent=\"-2147483647 2147483647 -2147483647 2147483647 -2147483647 2147483647\"");
  EXPECT_NE(Problem(image).find("more points"), std::string::npos) << Problem(image);
}
