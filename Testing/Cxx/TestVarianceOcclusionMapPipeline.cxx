// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The map in a pipeline: it is built once per input change and never again
// for anything downstream (isovalues, transfer functions, lights, cameras do
// not enter it); GetNumberOfBuilds counts builds; ProgressEvent rises to 1;
// AbortExecute from a progress observer stops a build; and the result does
// not depend on the number of threads.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVersionMacros.h"

#include <cstdio>
#include <vector>

namespace
{
struct ProgressLog
{
  std::vector<double> Values;
  double AbortAt = 2.0; // never
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ProgressLog*>(clientData);
  const double value = *static_cast<double*>(callData);
  log->Values.push_back(value);
  if (value >= log->AbortAt)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

bool Report(const char* what, bool ok)
{
  std::printf("%-60s %s\n", what, ok ? "ok" : "FAILED");
  return ok;
}

std::vector<float> Copy(vtkVarianceOcclusionMap* map)
{
  std::vector<float> values;
  for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
  {
    vtkDataArray* moments = map->GetLevel(level)->GetPointData()->GetArray("Moments");
    const float* data = static_cast<const float*>(moments->GetVoidPointer(0));
    values.insert(values.end(), data, data + moments->GetNumberOfValues());
  }
  return values;
}
} // namespace

int TestVarianceOcclusionMapPipeline(int, char*[])
{
  bool ok = true;
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-40, 40, -40, 40, -40, 40);
  vtkNew<vtkVarianceOcclusionMap> map;
  map->SetInputConnection(source->GetOutputPort());

  map->Update();
  map->Update();
  ok &= Report("Update twice: one build", map->GetNumberOfBuilds() == 1);
  map->GetOutput()->Modified(); // a consumer touching the output is no reason
  map->Update();
  ok &= Report("output Modified: no rebuild", map->GetNumberOfBuilds() == 1);

  // What renderers change between frames is not upstream of the map.
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colors;
  vtkNew<vtkLight> light;
  vtkNew<vtkCamera> camera;
  opacity->AddPoint(100.0, 0.5);
  colors->AddRGBPoint(100.0, 1.0, 0.5, 0.0);
  light->SetPosition(1.0, 2.0, 3.0);
  camera->Azimuth(30.0);
  map->Update();
  ok &= Report(
    "isovalue/transfer function/light/camera change: no rebuild", map->GetNumberOfBuilds() == 1);

  source->SetMaximum(300.0); // the input data changes
  map->Update();
  ok &= Report("input data changed: rebuild", map->GetNumberOfBuilds() == 2);
  map->SetNumberOfLevels(map->GetNumberOfLevels()); // same value: not a change
  map->Update();
  ok &= Report("same property value: no rebuild", map->GetNumberOfBuilds() == 2);
  map->SetNumberOfLevels(3);
  map->Update();
  ok &= Report("property changed: rebuild",
    map->GetNumberOfBuilds() == 3 && map->GetNumberOfBuiltLevels() == 3);

  // Progress: non-decreasing, several steps, ending at 1.
  ProgressLog log;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(OnProgress);
  progress->SetClientData(&log);
  map->AddObserver(vtkCommand::ProgressEvent, progress);
  source->SetMaximum(250.0);
  map->Update();
  bool rising = log.Values.size() >= 4 && log.Values.back() == 1.0;
  for (size_t i = 1; i < log.Values.size(); ++i)
  {
    rising = rising && log.Values[i] >= log.Values[i - 1];
  }
  std::printf("progress:");
  for (double v : log.Values)
  {
    std::printf(" %.3f", v);
  }
  std::printf("\n");
  ok &= Report("ProgressEvent rises to 1", rising);

  // Abort from the observer once the build is under way. Only the calling
  // thread fires events, and it stops at its next check: the event that asked
  // for the abort is the map's last one, whichever thread did how much of the
  // work. What follows is VTK's contract, which changed in 9.3:
  //  - before 9.3 the pipeline sends no more progress after an abort, and
  //    clears AbortExecute when the next execution starts;
  //  - from 9.3 it always ends with a ProgressEvent of 1.0, empties the
  //    output of an algorithm whose CheckAbort said so and sets ABORTED in
  //    its output information, and leaves AbortExecute set for the caller
  //    to clear.
  log.Values.clear();
  log.AbortAt = 0.1;
  source->SetMaximum(260.0);
  map->Update();
  // GetNumberOfBuilds counts finished builds: an aborted one leaves it.
  auto honoured = [&](int builds)
  {
    std::vector<double> ours = log.Values;
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    const bool pipelineEnd = !ours.empty() && ours.back() == 1.0;
    if (pipelineEnd)
    {
      ours.pop_back();
    }
    const bool contract =
      pipelineEnd && map->GetOutputInformation(0)->Get(vtkAlgorithm::ABORTED()) == 1;
    map->SetAbortExecute(0);
#else
    const bool contract = true;
#endif
    int asked = 0;
    for (double v : ours)
    {
      asked += v >= log.AbortAt ? 1 : 0;
    }
    const double last = ours.empty() ? 0.0 : ours.back();
    std::printf("  aborted at progress %.3f after %zu events, build %d, %d levels%s\n", last,
      ours.size(), map->GetNumberOfBuilds(), map->GetNumberOfBuiltLevels(),
      contract ? "" : "; VTK's abort contract is not met");
    return contract && map->GetNumberOfBuilds() == builds && map->GetNumberOfBuiltLevels() == 0 &&
      map->GetOutput()->GetNumberOfBlocks() == 0 && asked == 1 && last >= log.AbortAt && last < 1.0;
  };
  ok &= Report("AbortExecute stops the build at the next check", honoured(4));

  // With one thread the calling thread does every slice, so how soon the
  // build stops is deterministic: progress is reported every 0.02, so the
  // abort lands before 0.1 + 0.02 + one slice's share. No slice of this
  // 81^3 input's passes weighs more than 0.02 (level 0 has 41 slices and
  // about 70% of the work).
  log.Values.clear();
  vtkSMPTools::Initialize(1);
  source->SetMaximum(265.0);
  map->Update();
  vtkSMPTools::Initialize(0);
  // The map's own last event: VTK 9.3+ ends every execution with 1.0.
  const size_t pipelineEnd =
    VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0) && !log.Values.empty() ? 1 : 0;
  const double stoppedAt =
    log.Values.size() > pipelineEnd ? log.Values[log.Values.size() - 1 - pipelineEnd] : 1.0;
  ok &= Report("with one thread it stops before 0.14", honoured(4) && stoppedAt < 0.14);

  // The next change builds again, completely.
  log.Values.clear();
  log.AbortAt = 2.0;
  source->SetMaximum(270.0);
  map->Update();
  ok &= Report("builds again after an abort",
    map->GetNumberOfBuilds() == 5 && map->GetNumberOfBuiltLevels() == 3 && !log.Values.empty() &&
      log.Values.back() == 1.0);
  map->RemoveObserver(progress);

  // Same values with one thread as with all of them: chunks only split work.
  const std::vector<float> parallel = Copy(map);
  vtkSMPTools::Initialize(1);
  source->SetMaximum(270.5);
  map->Update();
  source->SetMaximum(270.0);
  map->Update();
  const std::vector<float> serial = Copy(map);
  vtkSMPTools::Initialize(0);
  ok &=
    Report("one thread gives the same bits as several", !parallel.empty() && parallel == serial);
  ok &= Report("and matches the reference",
    vtkVarianceOcclusionTest::MaximumError(source->GetOutput(), map) < 2e-6);
  return ok ? 0 : 1;
}
