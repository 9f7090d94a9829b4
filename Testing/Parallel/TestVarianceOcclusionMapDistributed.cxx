// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The distributed map under MPI (run by ctest as mpirun -np 2, and also
// valid at np = 1 and np = 4): each process takes a z-slab of a wavelet
// volume, with ghost layers, and builds the map with the controller. The
// oracle is the serial map of the whole volume, built on every process:
//  - the normalisation equals the serial one exactly (one global range);
//  - every global level equals the serial level everywhere, and every local
//    level equals it at its grid points in the owned slab, within 1e-5 (the
//    moments lie in [0, 1]; a level is a float32 cascade of ~100 weighted
//    terms each, whose rounding stays under 100 x 6e-8 = 6e-6), NaN failing;
//  - the reach rule: with 20 ghost layers (5 sigma of level 1) levels 0 and
//    1 are local and 2 and 3 global; FirstGlobalLevel 0 makes all global;
//  - a process without data (a .mha read on one rank) makes every process
//    fail with the message that says how to distribute it, and none hangs;
//  - the serial fallback: a controller of one process builds the serial map
//    bit for bit.

#include "vtkVarianceOcclusionMap.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDummyController.h"
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages += static_cast<const char*>(data);
  }
  std::string Messages;
};

int Failures = 0;
void Check(bool ok, int rank, const std::string& what)
{
  if (!ok)
  {
    std::printf("rank %d: FAILED %s\n", rank, what.c_str());
    ++Failures;
  }
}

/// Largest difference between a level of `map` and the serial level at the
/// serial level's grid points inside `box` (world coordinates, an empty box:
/// everywhere); NaN when a value is NaN or a point has no counterpart.
double LevelDifference(vtkImageData* level, vtkImageData* serial, const double box[6])
{
  double worst = 0.0;
  vtkDataArray* a = level->GetPointData()->GetArray("Moments");
  vtkDataArray* b = serial->GetPointData()->GetArray("Moments");
  const int C = b->GetNumberOfComponents();
  for (vtkIdType p = 0; p < serial->GetNumberOfPoints(); ++p)
  {
    double x[3];
    serial->GetPoint(p, x);
    if (box[0] <= box[1] &&
      (x[0] < box[0] || x[0] > box[1] || x[1] < box[2] || x[1] > box[3] || x[2] < box[4] ||
        x[2] > box[5]))
    {
      continue;
    }
    const vtkIdType q = level->FindPoint(x);
    double y[3];
    if (q < 0)
    {
      return std::nan("");
    }
    level->GetPoint(q, y);
    if (std::abs(y[0] - x[0]) + std::abs(y[1] - x[1]) + std::abs(y[2] - x[2]) > 1e-9)
    {
      return std::nan("");
    }
    for (int c = 0; c < C; ++c)
    {
      const double d = std::abs(a->GetComponent(q, c) - b->GetComponent(p, c));
      if (!(d <= worst))
      {
        worst = d; // NaN propagates
      }
    }
  }
  return worst;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();

  // The whole volume: odd sizes, so that halvings keep a last sample.
  const int whole[6] = { 0, 70, 0, 62, 0, 8 * 16 - 1 };
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(whole[0], whole[1], whole[2], whole[3], whole[4], whole[5]);
  source->Update();
  vtkImageData* volume = source->GetOutput();

  vtkNew<vtkVarianceOcclusionMap> serial;
  serial->SetInputData(volume);
  serial->Update();

  // The serial fallback: one process is the serial build, bit for bit.
  {
    vtkNew<vtkDummyController> one;
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetController(one);
    map->SetInputData(volume);
    map->Update();
    for (int level = 0; level < serial->GetNumberOfBuiltLevels(); ++level)
    {
      const double none[6] = { 0, -1, 0, -1, 0, -1 };
      const double d = LevelDifference(map->GetLevel(level), serial->GetLevel(level), none);
      Check(d == 0.0, rank, "one process is the serial map, level " + std::to_string(level));
    }
    Check(map->GetBuiltFirstGlobalLevel() == map->GetNumberOfBuiltLevels(), rank,
      "one process has no global level");
  }

  // This process's slab along z (pieces share their boundary plane, as
  // vtkExtentTranslator splits), with ghost layers. Slab starts are
  // multiples of 16, so that the local levels' grids (every 2 and 4 points)
  // line up with the serial ones.
  const int slab = (whole[5] + 1) / size / 16 * 16;
  int piece[6] = { whole[0], whole[1], whole[2], whole[3], rank * slab,
    rank == size - 1 ? whole[5] : (rank + 1) * slab };
  auto run = [&](int ghost, int firstGlobal, const char* name, int expectFirstGlobal)
  {
    int extent[6];
    std::copy_n(piece, 6, extent);
    extent[4] = std::max(whole[4], piece[4] - ghost);
    extent[5] = std::min(whole[5], piece[5] + ghost);
    vtkNew<vtkExtractVOI> voi;
    voi->SetInputData(volume);
    voi->SetVOI(extent);
    voi->Update();
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetController(controller);
    map->SetWholeExtent(const_cast<int*>(whole));
    map->SetPieceExtent(piece);
    map->SetFirstGlobalLevel(firstGlobal);
    map->SetInputConnection(voi->GetOutputPort());
    map->Update();
    const std::string label = std::string(name) + ": ";
    Check(map->GetNumberOfBuiltLevels() == serial->GetNumberOfBuiltLevels(), rank,
      label + "built every level");
    if (map->GetNumberOfBuiltLevels() != serial->GetNumberOfBuiltLevels())
    {
      return;
    }
    Check(map->GetScalarShift() == serial->GetScalarShift() &&
        map->GetScalarScale() == serial->GetScalarScale(),
      rank, label + "one normalisation");
    if (size > 1)
    {
      Check(map->GetBuiltFirstGlobalLevel() == expectFirstGlobal, rank,
        label + "first global level " + std::to_string(map->GetBuiltFirstGlobalLevel()) +
          ", expected " + std::to_string(expectFirstGlobal));
    }
    double bounds[6];
    volume->GetBounds(bounds);
    bounds[4] = piece[4];
    bounds[5] = piece[5];
    for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
    {
      const bool global = level >= map->GetBuiltFirstGlobalLevel();
      const double none[6] = { 0, -1, 0, -1, 0, -1 };
      const double d =
        LevelDifference(map->GetLevel(level), serial->GetLevel(level), global ? none : bounds);
      std::printf("rank %d %s level %d (%s): max |difference| %.3g\n", rank, name, level,
        global ? "global" : "local", d);
      Check(d <= 1e-5, rank, label + "level " + std::to_string(level) + " equals the serial map");
    }
    if (rank == 0)
    {
      std::printf("%s: %g bytes sent per process\n", name, map->GetCommunicationSize());
    }
  };
  run(20, -1, "ghost 20", 2);
  run(20, 0, "all global", 0);
  run(4, -1, "ghost 4", 0);

  // A process without data: every process fails, with the message.
  if (size > 1)
  {
    vtkNew<ErrorCatcher> errors;
    vtkNew<vtkVarianceOcclusionMap> map;
    map->AddObserver(vtkCommand::ErrorEvent, errors);
    map->SetController(controller);
    map->SetWholeExtent(const_cast<int*>(whole));
    vtkNew<vtkImageData> empty;
    map->SetInputData(rank == 0 ? volume : empty.Get());
    map->Update();
    Check(map->GetNumberOfBuiltLevels() == 0, rank, "no map when a process has no data");
    if (rank == 0)
    {
      Check(errors->Messages.find("ResampleToImage") != std::string::npos, rank,
        "the error says how to distribute the data: " + errors->Messages);
    }
  }

  int failures = Failures, total = 0;
  controller->AllReduce(&failures, &total, 1, vtkCommunicator::SUM_OP);
  if (rank == 0)
  {
    std::printf(total == 0 ? "distributed map ok\n" : "distributed map FAILED\n");
  }
  controller->Finalize();
  return total == 0 ? 0 : 1;
}
