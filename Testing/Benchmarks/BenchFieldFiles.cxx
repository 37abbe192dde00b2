// The in-process parts of `tfd field` and `tfd topology` on the default design, for
// field_files.py to set beside the whole processes: sampling (tfdDesignField as a first run, with
// fresh output memory, as a process gets it) and detection (tfdDegeneratePoints with clusters
// merged, as `tfd topology` runs it), on N x N grids. And the choice of the default encoding:
// the 2048^2 field written (flushed to disk) and read back, raw against VTK's LZ4 compressor,
// with tfd's file settings (docs/arrays.md).
#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"

#include "DesignFile.h"

#include "tfdTensorArrays.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <sys/stat.h>
#include <string>
#include <unistd.h>

namespace
{
vtkSmartPointer<tfdDesign> DefaultDesign(int n)
{
  tfd::Design d = tfd::LoadDesign(TFD_DEFAULT_DESIGN);
  d.domain.resolution = { n, n };
  auto design = vtkSmartPointer<tfdDesign>::New();
  design->SetDesign(d);
  return design;
}

void BM_Sample(benchmark::State& state)
{
  vtkSmartPointer<tfdDesign> design = DefaultDesign(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    vtkNew<tfdDesignField> filter;
    filter->SetDesign(design);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput());
  }
}

void BM_Detect(benchmark::State& state)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(DefaultDesign(static_cast<int>(state.range(0))));
  field->Update();
  for (auto _ : state)
  {
    vtkNew<tfdDegeneratePoints> points;
    points->SetInputData(field->GetOutput());
    points->SetMergeClusters(true);
    points->Update();
    benchmark::DoNotOptimize(points->GetOutput());
  }
}

// The field as tfd writes it: derived arrays in single precision.
vtkSmartPointer<vtkImageData> FileField(int n)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(DefaultDesign(n));
  field->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(field->GetOutput());
  tfd::UseSinglePrecisionDerivedArrays(image->GetPointData());
  return image;
}

std::string FilePath(const char* codec)
{
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/tfd-bench-" + std::to_string(getpid()) +
    "-" + codec + ".vti";
}

void Write(vtkImageData* image, const std::string& path, bool lz4)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetHeaderTypeToUInt64();
  if (lz4)
  {
    writer->SetCompressorTypeToLZ4();
  }
  else
  {
    writer->SetCompressorTypeToNone();
  }
  writer->Write();
  const int fd = open(path.c_str(), O_RDONLY); // flushed, as tfd's atomic saves do
  fsync(fd);
  close(fd);
}

void BM_Write(benchmark::State& state)
{
  const bool lz4 = state.range(1) != 0;
  vtkSmartPointer<vtkImageData> image = FileField(static_cast<int>(state.range(0)));
  const std::string path = FilePath(lz4 ? "lz4" : "raw");
  for (auto _ : state)
  {
    Write(image, path, lz4);
  }
  struct stat file;
  state.counters["MB"] = stat(path.c_str(), &file) == 0 ? file.st_size / 1e6 : 0.0;
  std::remove(path.c_str());
}

void BM_Read(benchmark::State& state)
{
  const bool lz4 = state.range(1) != 0;
  const std::string path = FilePath(lz4 ? "lz4" : "raw");
  Write(FileField(static_cast<int>(state.range(0))), path, lz4);
  for (auto _ : state)
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    benchmark::DoNotOptimize(reader->GetOutput());
  }
  std::remove(path.c_str());
}

void Codecs(benchmark::internal::Benchmark* b)
{
  b->Args({ 2048, 0 })->Args({ 2048, 1 })->ArgNames({ "grid", "lz4" });
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void Grids(benchmark::internal::Benchmark* b)
{
  b->Arg(2048)->Arg(4096)->ArgName("grid")->Unit(benchmark::kMillisecond)->UseRealTime();
}
} // namespace

BENCHMARK(BM_Sample)->Name("DefaultDesign/sample")->Apply(Grids)->MinTime(1.0);
BENCHMARK(BM_Detect)->Name("DefaultDesign/detect")->Apply(Grids)->MinTime(1.0);
BENCHMARK(BM_Write)->Name("FieldFile/write")->Apply(Codecs)->MinTime(2.0);
BENCHMARK(BM_Read)->Name("FieldFile/read")->Apply(Codecs)->MinTime(2.0);

// No peer here: field_files.py reads the times (--benchmark_format=json) and compares the
// processes with them.
BENCHMARK_MAIN();
