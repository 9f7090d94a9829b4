// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkVarianceOcclusionMap: build time, memory, and two
// yardsticks measured in the same run on the same volumes:
//  (a) the bandwidth floor: stream the input once and write a buffer of the
//      map's size once, with memcpy, on as many threads as the build uses;
//  (b) the same pyramid built from stock VTK imaging filters, the way a user
//      would write it today.
// Beside each CPU row, a GPU row: the same map built by
// vtkVarianceOcclusionGPUMapBuilder in an offscreen render window (timed to
// glFinish), the upload of the CPU levels that it avoids, its GPU memory,
// and its largest difference from the CPU levels.
// Prints a table, or JSON with --json. Nothing here is a pass/fail test.
//
// Usage: vtkVarianceOcclusionMapBenchmark [--json] [--quick] [--map-only] [--no-gpu]
//          [--runs N] [--data DIR] [--sizes 128,256,512]

#include "vtkVarianceOcclusionGPUMapBuilder.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliMedian.h"
#include "vtkVarianceOcclusionCliProgram.h"

#include "vtkDataArray.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkImageMathematics.h"
#include "vtkImageShiftScale.h"
#include "vtkImageShrink3D.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkVarianceOcclusionOpenGL.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <time.h>
#include <unistd.h>
#include <vector>

namespace
{
/// CPU time of the whole process (all threads), in seconds.
double ProcessCpuSeconds()
{
  timespec now;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

/// Milliseconds of each of `runs` calls of f, median; the median CPU
/// milliseconds (all threads) in *cpuMs when given.
double MedianMs(int runs, const std::function<void()>& f, double* cpuMs = nullptr)
{
  std::vector<double> times, cpu;
  for (int r = 0; r < runs; ++r)
  {
    const double cpuStart = ProcessCpuSeconds();
    const double start = vtkTimerLog::GetUniversalTime();
    f();
    times.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
    cpu.push_back(1000.0 * (ProcessCpuSeconds() - cpuStart));
  }
  if (cpuMs)
  {
    *cpuMs = vtkVarianceOcclusionCliMedian(cpu);
  }
  return vtkVarianceOcclusionCliMedian(times);
}

/// The 1-minute load average: other work on the machine skews timings.
double LoadAverage()
{
  double load = -1.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r"))
  {
    if (std::fscanf(f, "%lf", &load) != 1)
    {
      load = -1.0;
    }
    std::fclose(f);
  }
  return load;
}

/// Resident set size now, in MiB (from /proc; 0 where it is not available).
double ResidentMiB()
{
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r"))
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// (a): every input byte read once and every map byte written once. The
/// input is copied in cache-sized pieces into a small per-thread buffer and
/// the map is written from one, so only the two streams reach memory.
struct BandwidthFloor
{
  std::vector<char> Output;
  double Run(const void* input, size_t inputBytes, size_t outputBytes)
  {
    if (this->Output.size() != outputBytes)
    {
      this->Output.assign(outputBytes, 1); // touch the pages outside the timing
    }
    const size_t piece = 64 * 1024;
    const char* in = static_cast<const char*>(input);
    char* out = this->Output.data();
    const vtkIdType inPieces = static_cast<vtkIdType>((inputBytes + piece - 1) / piece);
    const vtkIdType outPieces = static_cast<vtkIdType>((outputBytes + piece - 1) / piece);
    return MedianMs(5,
      [&]()
      {
        vtkSMPTools::For(0, inPieces + outPieces, 16,
          [&](vtkIdType begin, vtkIdType end)
          {
            std::vector<char> buffer(piece);
            for (vtkIdType p = begin; p < end; ++p)
            {
              if (p < inPieces)
              {
                const size_t offset = static_cast<size_t>(p) * piece;
                std::memcpy(buffer.data(), in + offset, std::min(piece, inputBytes - offset));
              }
              else
              {
                const size_t offset = static_cast<size_t>(p - inPieces) * piece;
                std::memcpy(out + offset, buffer.data(), std::min(piece, outputBytes - offset));
              }
            }
          });
      });
  }
};

/// (b): the map from stock filters, as in the class's documentation: the
/// normalised value and its square as two components, a 2x averaging shrink
/// to the start level, then per level a Gaussian of the level's width (in
/// the level's voxels) and a 2x shrink to the next.
struct StockPipeline
{
  vtkNew<vtkImageShiftScale> Normalise;
  vtkNew<vtkImageMathematics> Square;
  vtkNew<vtkImageAppendComponents> Append;
  vtkNew<vtkImageShrink3D> FirstShrink;
  std::vector<vtkSmartPointer<vtkImageGaussianSmooth>> Blurs;
  std::vector<vtkSmartPointer<vtkImageShrink3D>> Shrinks;

  StockPipeline(vtkImageData* input, double shift, double scale, int levels)
  {
    this->Normalise->SetInputData(input);
    this->Normalise->SetShift(-shift);
    this->Normalise->SetScale(scale);
    this->Normalise->SetOutputScalarTypeToFloat();
    this->Square->SetOperationToSquare();
    this->Square->SetInputConnection(this->Normalise->GetOutputPort());
    this->Append->AddInputConnection(this->Normalise->GetOutputPort());
    this->Append->AddInputConnection(this->Square->GetOutputPort());
    this->FirstShrink->SetInputConnection(this->Append->GetOutputPort());
    this->FirstShrink->SetShrinkFactors(2, 2, 2);
    this->FirstShrink->AveragingOn();
    vtkAlgorithmOutput* previous = this->FirstShrink->GetOutputPort();
    for (int level = 0; level < levels; ++level)
    {
      if (level > 0)
      {
        auto shrink = vtkSmartPointer<vtkImageShrink3D>::New();
        shrink->SetInputConnection(previous);
        shrink->SetShrinkFactors(2, 2, 2);
        shrink->AveragingOn();
        this->Shrinks.push_back(shrink);
        previous = shrink->GetOutputPort();
      }
      // Each level's footprint has a sigma of 2 of its own voxels: a shrink
      // adds 1/16 level voxel^2 of variance, the previous level 1, the
      // Gaussian the rest. Default radius factor (1.5 sigma).
      const double sigma = std::sqrt(4.0 - 0.0625 - (level > 0 ? 1.0 : 0.0));
      auto blur = vtkSmartPointer<vtkImageGaussianSmooth>::New();
      blur->SetInputConnection(previous);
      blur->SetDimensionality(3);
      blur->SetStandardDeviations(sigma, sigma, sigma);
      this->Blurs.push_back(blur);
      previous = blur->GetOutputPort();
    }
  }
  void Update()
  {
    for (auto& blur : this->Blurs)
    {
      blur->Update();
    }
  }
  size_t OutputBytes()
  {
    size_t bytes = 0;
    for (auto& blur : this->Blurs)
    {
      bytes += blur->GetOutput()->GetPointData()->GetScalars()->GetDataSize() * sizeof(float);
    }
    return bytes;
  }
};

/// The GPU row of a volume: the builder's first build and median rebuild
/// (each to glFinish), the upload of the CPU map's levels that it avoids (as
/// the mapper's UploadLevels makes them), its GPU memory, and the largest
/// difference of its levels from the CPU map's.
struct GPURow
{
  bool Measured = false;
  double FirstMs = 0, MedianMs = 0, UploadMs = 0, TextureMiB = 0, MaxDifference = 0;
};

GPURow MeasureGPU(
  vtkOpenGLRenderWindow* window, vtkImageData* volume, vtkVarianceOcclusionMap* cpu, int runs)
{
  GPURow row;
  vtkNew<vtkVarianceOcclusionMap> plan;
  plan->SetNumberOfMoments(cpu->GetNumberOfMoments());
  vtkNew<vtkVarianceOcclusionGPUMapBuilder> builder;
  window->MakeCurrent();
  double start = vtkTimerLog::GetUniversalTime();
  if (!builder->Build(window, plan, volume))
  {
    std::fprintf(stderr, "GPU build failed: %s\n", builder->GetFailureReason().c_str());
    return row;
  }
  glFinish();
  row.FirstMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  vtkDataArray* input = volume->GetPointData()->GetScalars();
  row.MedianMs = MedianMs(runs,
    [&]()
    {
      input->Modified();
      builder->Build(window, plan, volume);
      glFinish();
    });
  row.TextureMiB = builder->GetTextureMemorySize() / (1024.0 * 1024.0);
  for (int level = 0; level < cpu->GetNumberOfBuiltLevels(); ++level)
  {
    vtkDataArray* moments = cpu->GetLevel(level)->GetPointData()->GetArray("Moments");
    vtkSmartPointer<vtkDataArray> downloaded = builder->DownloadLevel(level);
    const auto* a = static_cast<const float*>(moments->GetVoidPointer(0));
    const auto* b = static_cast<const float*>(downloaded->GetVoidPointer(0));
    for (vtkIdType v = 0; v < moments->GetNumberOfValues(); ++v)
    {
      const double difference = std::abs(double(a[v]) - double(b[v]));
      row.MaxDifference =
        difference > row.MaxDifference || std::isnan(difference) ? difference : row.MaxDifference;
    }
  }
  // The upload a GPU build avoids: the CPU levels into RGBA32F textures.
  std::vector<vtkSmartPointer<vtkTextureObject>> textures(cpu->GetNumberOfBuiltLevels());
  row.UploadMs = MedianMs(runs,
    [&]()
    {
      for (int level = 0; level < cpu->GetNumberOfBuiltLevels(); ++level)
      {
        vtkImageData* image = cpu->GetLevel(level);
        vtkDataArray* moments = image->GetPointData()->GetArray("Moments");
        int dims[3];
        image->GetDimensions(dims);
        auto& texture = textures[level];
        texture = vtkSmartPointer<vtkTextureObject>::New();
        texture->SetContext(window);
        texture->SetInternalFormat(GL_RGBA32F);
        texture->SetFormat(GL_RGBA);
        texture->SetDataType(GL_FLOAT);
        texture->Create3DFromRaw(
          dims[0], dims[1], dims[2], 4, VTK_FLOAT, moments->GetVoidPointer(0));
      }
      glFinish();
    });
  for (auto& texture : textures)
  {
    texture->ReleaseGraphicsResources(window);
  }
  builder->ReleaseGraphicsResources(window);
  row.Measured = true;
  return row;
}

struct Row
{
  std::string Name;
  std::string Type;
  int Dims[3];
  double FirstMs = 0, MedianMs = 0, CpuMs = 0, FloorMs = 0, StockMs = 0;
  int Runs = 0, StockRuns = 0;
  double MapMiB = 0, WorkMiB = 0, ResidentGrowthMiB = 0;
  GPURow GPU;
};

Row Measure(const std::string& name, vtkImageData* volume, int moments, int runs, int stockRuns,
  vtkOpenGLRenderWindow* window)
{
  Row row;
  row.Name = name;
  row.Type = volume->GetScalarTypeAsString();
  volume->GetDimensions(row.Dims);
  row.Runs = runs;
  row.StockRuns = stockRuns;

  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputData(volume);
    map->SetNumberOfMoments(moments);
    const double before = ResidentMiB();
    const double start = vtkTimerLog::GetUniversalTime();
    map->Update();
    row.FirstMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
    row.ResidentGrowthMiB = ResidentMiB() - before;
    // Rebuilds: the input data changes (Modified), the buffers are reused.
    vtkDataArray* input = volume->GetPointData()->GetScalars();
    row.MedianMs = MedianMs(
      runs,
      [&]()
      {
        input->Modified(); // as when the data changes: the image's MTime follows
        map->Update();
      },
      &row.CpuMs);
    row.MapMiB = map->GetMapMemorySize() / (1024.0 * 1024.0);
    row.WorkMiB = map->GetWorkingMemorySize() / (1024.0 * 1024.0);

    BandwidthFloor floor;
    vtkDataArray* scalars = volume->GetPointData()->GetScalars();
    row.FloorMs = floor.Run(scalars->GetVoidPointer(0),
      static_cast<size_t>(scalars->GetDataSize()) * scalars->GetDataTypeSize(),
      map->GetMapMemorySize());

    if (window)
    {
      row.GPU = MeasureGPU(window, volume, map, std::min(runs, 3));
    }

    if (stockRuns > 0)
    {
      StockPipeline stock(
        volume, map->GetScalarShift(), map->GetScalarScale(), map->GetNumberOfBuiltLevels());
      stock.Update(); // first run allocates; not counted
      row.StockMs = MedianMs(stockRuns,
        [&]()
        {
          input->Modified();
          stock.Update();
        });
    }
  }
  return row;
}

vtkSmartPointer<vtkImageData> Synthetic(int n, int type)
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(n);
  if (type == VTK_UNSIGNED_CHAR)
  {
    scene->Update();
    return scene->GetOutput();
  }
  // uint16: the same scene spread over 16 bits.
  vtkNew<vtkImageShiftScale> widen;
  widen->SetInputConnection(scene->GetOutputPort());
  widen->SetScale(257.0);
  widen->SetOutputScalarTypeToUnsignedShort();
  widen->Update();
  return widen->GetOutput();
}

int Run(int argc, char* argv[])
{
  bool json = false;
  bool quick = false;
  bool mapOnly = false;
  bool noGPU = false;
  int runs = 7;
  // Two moments by default: what the stock pipeline (b) and the paper build.
  int moments = 2;
  std::string dataDir;
  std::vector<int> sizes = { 128, 256, 512 };
  vtkVarianceOcclusionCliArguments args(argc, argv);
  args.SetUsage("Usage: vtkVarianceOcclusionMapBenchmark [options]\n"
                "Times the occlusion map's build beside a memcpy floor and stock VTK filters.\n");
  args.AddFlag("--json", &json, "Print JSON instead of a table.");
  args.AddFlag("--quick", &quick, "Stock filters once per volume, none at 512^3.");
  args.AddFlag("--map-only", &mapOnly, "Leave the stock filters out.");
  args.AddFlag("--no-gpu", &noGPU, "Leave the GPU builds out (no render window).");
  args.AddInteger("--runs", &runs, 1, 1000, "Map rebuilds per volume (median printed). Default 7.");
  args.AddInteger("--moments", &moments, 2, 4,
    "Moments per voxel: 2 (default, as the stock pipeline and the paper) or 4 (the map's "
    "default, for the four-moment estimators).");
  args.AddDataDirectory(&dataDir);
  args.AddIntegers(
    "--sizes", &sizes, 8, 1024, "n,n,...: the synthetic scene's resolutions. Default 128,256,512.");
  const int status = args.Parse();
  if (status >= 0)
  {
    return status;
  }

  // One offscreen window for the GPU builds: its context is all they need.
  vtkSmartPointer<vtkRenderWindow> renderWindow;
  vtkOpenGLRenderWindow* window = nullptr;
  if (!noGPU)
  {
    renderWindow = vtkSmartPointer<vtkRenderWindow>::New();
    renderWindow->SetOffScreenRendering(1);
    renderWindow->SetSize(8, 8);
    renderWindow->Render(); // makes the context
    window = vtkOpenGLRenderWindow::SafeDownCast(renderWindow);
  }

  const double loadBefore = LoadAverage();
  std::vector<Row> rows;
  std::vector<std::string> notes;
  for (int n : sizes)
  {
    for (int type : { VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT })
    {
      auto volume = Synthetic(n, type);
      // The stock pipeline takes seconds and GiBs at 512^3: fewer runs there.
      const int stockRuns = mapOnly ? 0 : quick ? (n >= 512 ? 0 : 1) : (n >= 512 ? 1 : 5);
      rows.push_back(
        Measure("scene " + std::to_string(n), volume, moments, runs, stockRuns, window));
    }
  }
  for (const char* scan : { "engine.mha", "bunny.mha", "foot.mha", "headsq.mha" })
  {
    const std::string path = dataDir + "/" + scan;
    if (!vtksys::SystemTools::FileExists(path, true))
    {
      notes.push_back(std::string("skipped ") + scan + ": not found in " + dataDir);
      continue;
    }
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    rows.push_back(Measure(scan, reader->GetOutput(), moments, runs,
      mapOnly   ? 0
        : quick ? 1
                : 5,
      window));
  }
  notes.push_back("moments: " + std::to_string(moments) + " per voxel (--moments)");
  notes.push_back("threads: " + std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " (" +
    vtkSMPTools::GetBackend() + ")");
  notes.push_back("build: median of " + std::to_string(runs) +
    " rebuilds after scalars->Modified(), buffers reused (cpu: all threads); first: the first "
    "build of a new filter, page faults included");
  notes.push_back(
    "floor (a): input read once + map-sized buffer written once, memcpy, all threads");
  notes.push_back(std::string("stock (b): vtkImageShiftScale, vtkImageMathematics square, ") +
    "vtkImageAppendComponents, vtkImageShrink3D, vtkImageGaussianSmooth per level; median of " +
    (quick ? "1 run (none at 512^3)" : "5 runs (1 at 512^3)") + ", after one untimed run");
  if (window)
  {
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    notes.push_back(std::string("gpu: vtkVarianceOcclusionGPUMapBuilder on ") +
      (renderer ? renderer : "an unknown GL") + ", float32, " + std::to_string(moments) +
      " moments; build: median of " + std::to_string(std::min(runs, 3)) +
      " rebuilds to glFinish, textures reused; upload: " +
      "the CPU levels into RGBA32F textures, what the GPU build avoids; max diff: largest " +
      "|GPU - CPU| over every level's moments");
  }
  char load[160];
  std::snprintf(load, sizeof(load),
    "load average (1 min) at start %.2f, at end %.2f, on %u cores: other processes skew the times",
    loadBefore, LoadAverage(), std::thread::hardware_concurrency());
  notes.push_back(load);

  if (json)
  {
    std::printf("{\n  \"rows\": [\n");
    for (size_t r = 0; r < rows.size(); ++r)
    {
      const Row& row = rows[r];
      std::printf("    {\"name\": \"%s\", \"type\": \"%s\", \"dims\": [%d, %d, %d], "
                  "\"first_ms\": %.3f, \"median_ms\": %.3f, \"cpu_ms\": %.3f, \"runs\": %d, "
                  "\"floor_ms\": %.3f, "
                  "\"stock_ms\": %.3f, \"stock_runs\": %d, \"map_mib\": %.3f, "
                  "\"working_mib\": %.3f, \"rss_growth_mib\": %.3f",
        row.Name.c_str(), row.Type.c_str(), row.Dims[0], row.Dims[1], row.Dims[2], row.FirstMs,
        row.MedianMs, row.CpuMs, row.Runs, row.FloorMs, row.StockMs, row.StockRuns, row.MapMiB,
        row.WorkMiB, row.ResidentGrowthMiB);
      if (row.GPU.Measured)
      {
        std::printf(", \"gpu\": {\"first_ms\": %.3f, \"median_ms\": %.3f, \"upload_ms\": %.3f, "
                    "\"texture_mib\": %.3f, \"max_difference\": %.3g}",
          row.GPU.FirstMs, row.GPU.MedianMs, row.GPU.UploadMs, row.GPU.TextureMiB,
          row.GPU.MaxDifference);
      }
      std::printf("}%s\n", r + 1 < rows.size() ? "," : "");
    }
    std::printf("  ],\n  \"notes\": [\n");
    for (size_t i = 0; i < notes.size(); ++i)
    {
      std::printf("    \"%s\"%s\n", notes[i].c_str(), i + 1 < notes.size() ? "," : "");
    }
    std::printf("  ]\n}\n");
    return 0;
  }

  std::printf("%-14s %-14s %-13s %9s %9s %8s %9s %6s %10s %7s %8s %8s %8s\n", "volume", "type",
    "dims", "first ms", "build ms", "cpu ms", "floor ms", "/floor", "stock ms", "speedup",
    "map MiB", "work MiB", "RSS+ MiB");
  for (const Row& row : rows)
  {
    char dims[32];
    std::snprintf(dims, sizeof(dims), "%dx%dx%d", row.Dims[0], row.Dims[1], row.Dims[2]);
    char stock[32] = "-", speedup[32] = "-";
    if (row.StockRuns > 0)
    {
      std::snprintf(stock, sizeof(stock), "%.1f", row.StockMs);
      std::snprintf(speedup, sizeof(speedup), "%.1fx", row.StockMs / row.MedianMs);
    }
    std::printf("%-14s %-14s %-13s %9.2f %9.2f %8.2f %9.2f %6.2f %10s %7s %8.2f %8.2f %8.1f\n",
      row.Name.c_str(), row.Type.c_str(), dims, row.FirstMs, row.MedianMs, row.CpuMs, row.FloorMs,
      row.MedianMs / row.FloorMs, stock, speedup, row.MapMiB, row.WorkMiB, row.ResidentGrowthMiB);
  }
  if (window)
  {
    std::printf("\n%-14s %-14s %-13s %12s %12s %10s %13s %12s %9s\n", "volume", "type", "dims",
      "gpu first ms", "gpu build ms", "upload ms", "cpu+upload ms", "texture MiB", "max diff");
    for (const Row& row : rows)
    {
      if (!row.GPU.Measured)
      {
        continue;
      }
      char dims[32];
      std::snprintf(dims, sizeof(dims), "%dx%dx%d", row.Dims[0], row.Dims[1], row.Dims[2]);
      std::printf("%-14s %-14s %-13s %12.2f %12.2f %10.2f %13.2f %12.2f %9.2g\n", row.Name.c_str(),
        row.Type.c_str(), dims, row.GPU.FirstMs, row.GPU.MedianMs, row.GPU.UploadMs,
        row.MedianMs + row.GPU.UploadMs, row.GPU.TextureMiB, row.GPU.MaxDifference);
    }
  }
  for (const std::string& note : notes)
  {
    std::printf("# %s\n", note.c_str());
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run("vtkVarianceOcclusionMapBenchmark", argc, argv, Run,
    vtkVarianceOcclusionCliProgram::MessagesOneLine);
}
