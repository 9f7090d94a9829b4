// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Hard-shadow visibility of vtkVarianceOcclusionReferenceRenderer: a box
// floating over a floor, lit by a directional and by a positional light. A
// floor point is in the shadow exactly where the segment from it toward the
// light crosses the box (a slab test here). Pixels within one voxel of the
// analytic shadow's outline (where the sampled field may round either way)
// are not compared; every other floor pixel must match.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

using namespace vtkVarianceOcclusionReferenceTest;

namespace
{
const double Floor = 10.3;
const dvec3 BoxLower(24.3, 20.3, 30.3), BoxUpper(40.3, 36.3, 34.3);

/// Whether o + t d, t in (0, tMax], meets the box.
bool HitsBox(const dvec3& o, const dvec3& d, double tMax)
{
  double t0 = 1e-9, t1 = tMax;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < BoxLower[a] || o[a] > BoxUpper[a])
      {
        return false;
      }
      continue;
    }
    double ta = (BoxLower[a] - o[a]) / d[a], tb = (BoxUpper[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

bool Shadowed(const dvec3& p, bool positional, const dvec3& light)
{
  if (positional)
  {
    return HitsBox(p, light - p, 1.0);
  }
  return HitsBox(p, glm::normalize(light), std::numeric_limits<double>::infinity());
}

bool Check(vtkVarianceOcclusionReferenceRenderer* renderer, const char* what, bool positional,
  const dvec3& light)
{
  renderer->SetPositionalLight(positional);
  if (positional)
  {
    renderer->SetLightPosition(light.x, light.y, light.z);
  }
  else
  {
    renderer->SetLightDirection(light.x, light.y, light.z);
  }
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  int compared = 0, shadowed = 0, wrong = 0, skipped = 0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const dvec3 x = Position(image, p);
    if (Value(image, "HitMask", p) < 0.5 || std::abs(x.z - Floor) > 1e-3)
    {
      continue; // the box's top, or no hit
    }
    const bool expected = Shadowed(x, positional, light);
    bool nearOutline = false;
    for (const dvec3& offset : { dvec3(1, 0, 0), dvec3(-1, 0, 0), dvec3(0, 1, 0), dvec3(0, -1, 0) })
    {
      nearOutline = nearOutline || Shadowed(x + offset, positional, light) != expected;
    }
    if (nearOutline)
    {
      ++skipped;
      continue;
    }
    ++compared;
    shadowed += expected ? 1 : 0;
    const bool measured = Value(image, "ShadowVisibility", p) < 0.5;
    wrong += measured != expected ? 1 : 0;
  }
  const bool ok = compared > 2000 && shadowed > 200 && wrong == 0;
  std::printf("%s: %d floor pixels compared (%d in the shadow), %d near the outline skipped, %d "
              "wrong %s\n",
    what, compared, shadowed, skipped, wrong, ok ? "ok" : "FAILED");
  return ok;
}
} // namespace

int TestVarianceOcclusionReferenceShadow(int, char*[])
{
  auto volume = MakeVolume(64, 64, 64,
    [](const dvec3& x)
    {
      const double box = std::min({ x.x - BoxLower.x, BoxUpper.x - x.x, x.y - BoxLower.y,
        BoxUpper.y - x.y, x.z - BoxLower.z, BoxUpper.z - x.z });
      return std::max(Floor - x.z, box);
    });
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(volume);
  renderer->SetCamera(TopCamera(32.0, 32.0, 120.0, 30.0));
  renderer->SetImageSize(64, 64);
  renderer->SetIsovalue(0.0);
  renderer->ComputeRayTracedOcclusionOff();
  renderer->ComputeNeighbourhoodOcclusionOff();
  bool ok = true;
  ok &= Check(renderer, "directional light, oblique", false, dvec3(0.5, 0.25, 1.0));
  ok &= Check(renderer, "directional light, other side", false, dvec3(-0.6, -0.3, 1.0));
  ok &= Check(renderer, "positional light", true, dvec3(20.0, 24.0, 55.0));
  // A light below the floor: every floor point faces away from it.
  renderer->SetPositionalLight(false);
  renderer->SetLightDirection(0.2, 0.1, -1.0);
  renderer->Update();
  double visible = 0.0;
  for (vtkIdType p = 0; p < renderer->GetOutput()->GetNumberOfPoints(); ++p)
  {
    visible =
      vtkVarianceOcclusionTest::Worse(visible, Value(renderer->GetOutput(), "ShadowVisibility", p));
  }
  std::printf(
    "light from below: largest visibility %g (0) %s\n", visible, visible == 0.0 ? "ok" : "FAILED");
  ok &= visible == 0.0;
  return ok ? 0 : 1;
}
