// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The CPU reference renderer cuts as the mapper does: on the scene of
// vtkVarianceOcclusionTestCutScene.h, cut by a clipping plane and then by a
// cropping region that remove box B, every output (hit mask, map
// occlusion, exact neighbourhood occlusion, ray-traced occlusion, shadow
// visibility) must equal that of the volume that never had B, cut the same
// way (largest difference at most 1e-6), and with CutAwayMaterialOccludes
// on the occlusions and shadows must not (B still counts: a largest
// difference of at least 0.1 in each).

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestCutScene.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace vtkVarianceOcclusionReferenceTest;

namespace
{
const char* const Outputs[] = { "HitMask", "MapOcclusion", "NeighbourhoodOcclusion",
  "RayTracedOcclusion", "ShadowVisibility" };

vtkSmartPointer<vtkImageData> Render(bool withB, bool clip, bool occludes)
{
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(vtkVarianceOcclusionTest::Boxes(withB));
  renderer->SetIsovalue(110.0);
  renderer->SetImageSize(48, 48);
  renderer->SetNumberOfRays(32);
  renderer->SetLightDirection(1.6, -0.4, 1.0);
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(-0.1, 0.0, -0.3);
  camera->SetPosition(3.0, -1.6, 1.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(0.5, 10.0);
  renderer->SetCamera(camera);
  if (clip)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.1, 0.0, 0.0);
    plane->SetNormal(-1.0, 0.0, 0.0);
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(plane);
    renderer->SetClippingPlanes(planes);
  }
  else
  {
    renderer->CroppingOn();
    renderer->SetCroppingRegionPlanes(-2.0, 0.1, -2.0, 2.0, -2.0, 2.0);
    renderer->SetCroppingRegionFlags(0x2000);
  }
  renderer->GetOcclusionParameters()->SetCutAwayMaterialOccludes(occludes);
  renderer->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(renderer->GetOutput());
  return image;
}

double Largest(vtkImageData* a, vtkImageData* b, const char* name)
{
  double largest = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    largest =
      vtkVarianceOcclusionTest::Worse(largest, std::abs(Value(a, name, p) - Value(b, name, p)));
  }
  return largest;
}
}

int TestVarianceOcclusionReferenceCut(int, char*[])
{
  bool ok = true;
  for (bool clip : { true, false })
  {
    const auto without = Render(false, clip, false);
    const auto cut = Render(true, clip, false);
    const auto kept = Render(true, clip, true);
    for (const char* name : Outputs)
    {
      const double same = Largest(without, cut, name);
      const double differs = Largest(without, kept, name);
      const bool mustDiffer = std::string(name) != "HitMask";
      const bool passed = same <= 1e-6 && (!mustDiffer || differs >= 0.1);
      std::printf("%s, %-24s cut away: largest difference %.2e; kept occluding: %.3f: %s\n",
        clip ? "clipped" : "cropped", name, same, differs, passed ? "ok" : "FAILED");
      ok = ok && passed;
    }
  }
  return ok ? 0 : 1;
}
