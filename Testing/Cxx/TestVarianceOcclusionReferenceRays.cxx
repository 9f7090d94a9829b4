// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The ray-traced ambient occlusion of vtkVarianceOcclusionReferenceRenderer
// against geometry whose answer is known:
//  - a flat floor, level and tilted, is never occluded (away from the
//    volume's sides, where the clamped gradient bends the normal);
//  - the bottom of a deep narrow well is nearly fully occluded;
//  - the floor of a box's inside corner matches the analytic value;
//  - the view ray samples as VTK's does: its first sample one step past the
//    entry, and with no refinement its hit at the sample after a crossing.
//
// The corner: floor z = h, walls x = X and y = Y, the empty space is
// x < X, y < Y, z > h. From a floor point at distances d1 = X - x and
// d2 = Y - y from the walls, a cosine-weighted direction w = (u, v, c) has
// (u, v) uniformly distributed on the unit disk (Malley's method: the
// cosine-weighted hemisphere projects to the uniform disk). The ray meets wall
// x = X at distance d1 / u (u > 0) and wall y = Y at d2 / v, and leaves the
// empty space through the first of them, so with rays of length D it is
// occluded iff u >= a1 = d1 / D or v >= a2 = d2 / D (AllOrNothing). Hence
//   P = A(a1) + A(a2) - B(a1, a2),
// A(a) = (acos a - a sqrt(1 - a^2)) / pi (the disk's part with u >= a),
// B(a, b) = (F(sqrt(1 - b^2)) - F(a) - b (sqrt(1 - b^2) - a)) / pi (the part
// with u >= a and v >= b, zero when a^2 + b^2 >= 1),
// F(x) = (x sqrt(1 - x^2) + asin x) / 2.
// The walls are taller than D and the volume reaches D beyond the points, so
// they act as infinite. Each of N rays is a Bernoulli trial: the standard
// error of a pixel is sqrt(P (1 - P) / N). The field is a maximum of linear
// functions, which trilinear interpolation reproduces exactly away from the
// corner's edges, and D is a whole number of steps, so that every wall entry
// within D is sampled.
//
// LinearFalloff on the same corner: an occluded ray counts 1 - s / D, s the
// distance to the first wall, whose mean and variance come from a quadrature
// over the disk.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkVarianceOcclusionParameters.h"

#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace vtkVarianceOcclusionReferenceTest;

namespace
{
/// Mean and variance of max(0, 1 - s / D) over the uniform disk, s the
/// distance to the corner's first wall: midpoint quadrature in polar
/// coordinates (area element r dr dphi / pi).
void LinearFalloffMoments(double a1, double a2, double& mean, double& variance)
{
  const int nr = 400, nphi = 800;
  static std::vector<double> cosines, sines;
  if (cosines.empty())
  {
    for (int ip = 0; ip < nphi; ++ip)
    {
      const double phi = 2.0 * glm::pi<double>() * (ip + 0.5) / nphi;
      cosines.push_back(std::cos(phi));
      sines.push_back(std::sin(phi));
    }
  }
  double m1 = 0.0, m2 = 0.0;
  for (int ir = 0; ir < nr; ++ir)
  {
    const double r = (ir + 0.5) / nr;
    const double w = r / (nr * nphi * 0.5); // the weights sum to 1 over the disk
    for (int ip = 0; ip < nphi; ++ip)
    {
      const double u = r * cosines[ip], v = r * sines[ip];
      // Distance to the first wall ahead, in units of D.
      double s = 1e30;
      if (u > 0.0)
      {
        s = std::min(s, a1 / u);
      }
      if (v > 0.0)
      {
        s = std::min(s, a2 / v);
      }
      const double value = std::max(0.0, 1.0 - s);
      m1 += w * value;
      m2 += w * value * value;
    }
  }
  mean = m1;
  variance = std::max(0.0, m2 - m1 * m1);
}

bool TestFloor(const char* what, const std::function<double(const dvec3&)>& field)
{
  auto volume = MakeVolume(48, 48, 48, field);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(24.0, -30.0, 60.0);
  camera->SetFocalPoint(24.0, 24.0, 12.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(1.0, 300.0);
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(volume);
  renderer->SetCamera(camera);
  renderer->SetImageSize(48, 40);
  renderer->SetIsovalue(0.0);
  renderer->SetNumberOfRays(64);
  renderer->ComputeNeighbourhoodOcclusionOff();
  renderer->ComputeShadowVisibilityOff();
  bool ok = true;
  for (int model : { vtkVarianceOcclusionReferenceRenderer::AllOrNothing,
         vtkVarianceOcclusionReferenceRenderer::LinearFalloff })
  {
    renderer->SetOcclusionModel(model);
    renderer->Update();
    vtkImageData* image = renderer->GetOutput();
    int hits = 0;
    double largest = 0.0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      // Within a voxel of the volume's sides the clamped central differences
      // bend the normal (as they do in the mapper): not a flat floor there.
      const dvec3 x = Position(image, p);
      const bool interior = x.x >= 1.0 && x.x <= 46.0 && x.y >= 1.0 && x.y <= 46.0;
      if (Value(image, "HitMask", p) > 0.5 && interior)
      {
        ++hits;
        largest = vtkVarianceOcclusionTest::Worse(largest, Value(image, "RayTracedOcclusion", p));
      }
    }
    const bool pass = hits > 800 && largest == 0.0;
    std::printf("%s, %s: %d hit pixels, largest occlusion %g %s\n", what,
      model == 0 ? "all-or-nothing" : "linear fall-off", hits, largest, pass ? "ok" : "FAILED");
    ok &= pass;
  }
  return ok;
}

bool TestWell()
{
  // Solid below z = 10, and up to z = 50 except a well of radius 2.5 around
  // (20, 20): from its bottom the opening subtends half an angle of
  // atan(2.5 / 40), so rays of length D = 40 miss the walls only when
  // sin(theta) < 2.5 / 40: occlusion 1 - (2.5 / 40)^2 = 0.9961 at the axis.
  auto volume = MakeVolume(40, 40, 64,
    [](const dvec3& x)
    {
      const double rho = std::hypot(x.x - 20.0, x.y - 20.0);
      return std::max(10.0 - x.z, std::min(50.0 - x.z, rho - 2.5));
    });
  auto camera = TopCamera(20.0, 20.0, 100.0, 1.0);
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(volume);
  renderer->SetCamera(camera);
  renderer->SetImageSize(9, 9);
  renderer->SetIsovalue(0.0);
  renderer->SetNumberOfRays(1024);
  renderer->SetMaximumDistance(40.0);
  renderer->ComputeNeighbourhoodOcclusionOff();
  renderer->ComputeShadowVisibilityOff();
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  double smallest = 1.0, bottom = 1e30;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    bottom = std::min(bottom, std::abs(Position(image, p).z - 10.0));
    smallest = std::min(smallest, Value(image, "RayTracedOcclusion", p));
  }
  const double centre = Value(image, "RayTracedOcclusion", 4 + 9 * 4);
  const double expected = 1.0 - std::pow(2.5 / 40.0, 2.0);
  const double error = 3.0 * std::sqrt(expected * (1.0 - expected) / 1024.0) + 1.0 / 1024.0;
  const bool ok = smallest > 0.95 && std::abs(centre - expected) <= error && bottom < 0.01;
  std::printf(
    "well bottom: smallest occlusion %.4f (> 0.95), axis %.4f (expected %.4f +- %.4f) %s\n",
    smallest, centre, expected, error, ok ? "ok" : "FAILED");
  return ok;
}

bool TestCorner()
{
  const double h = 10.3, wallX = 40.3, wallY = 40.3, D = 20.0;
  auto volume = MakeVolume(64, 64, 64,
    [&](const dvec3& x) {
      return std::max({ h - x.z, x.x - wallX, x.y - wallY });
    });
  // The view covers x, y in [21, 39]: every point within D of both walls.
  auto camera = TopCamera(30.0, 30.0, 100.0, 9.0);
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(volume);
  renderer->SetCamera(camera);
  renderer->SetImageSize(24, 24);
  renderer->SetIsovalue(0.0);
  renderer->SetSampleDistance(0.5);
  renderer->SetMaximumDistance(D);
  renderer->SetNumberOfRays(256);
  renderer->ComputeNeighbourhoodOcclusionOff();
  renderer->ComputeShadowVisibilityOff();
  bool ok = true;
  for (int model : { vtkVarianceOcclusionReferenceRenderer::AllOrNothing,
         vtkVarianceOcclusionReferenceRenderer::LinearFalloff })
  {
    renderer->SetOcclusionModel(model);
    renderer->Update();
    vtkImageData* image = renderer->GetOutput();
    const int N = renderer->GetNumberOfRays();
    double sumError = 0.0, sumVariance = 0.0, largestZ = 0.0, largestError = 0.0;
    int pixels = 0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      const dvec3 x = Position(image, p);
      if (Value(image, "HitMask", p) < 0.5 || std::abs(x.z - h) > 1e-3)
      {
        continue;
      }
      const double a1 = (wallX - x.x) / D, a2 = (wallY - x.y) / D;
      double expected, variance;
      if (model == vtkVarianceOcclusionReferenceRenderer::AllOrNothing)
      {
        expected = DiskFractionBeyond(a1) + DiskFractionBeyond(a2) - DiskFractionBeyondBoth(a1, a2);
        variance = expected * (1.0 - expected);
      }
      else
      {
        LinearFalloffMoments(a1, a2, expected, variance);
      }
      const double measured = Value(image, "RayTracedOcclusion", p);
      const double error = measured - expected;
      sumError += error;
      sumVariance += variance / N;
      largestError = vtkVarianceOcclusionTest::Worse(largestError, std::abs(error));
      largestZ = vtkVarianceOcclusionTest::Worse(
        largestZ, std::abs(error) / std::sqrt(std::max(variance / N, 1e-12)));
      ++pixels;
    }
    // The mean error over the pixels, in standard errors of that mean.
    const double z = sumError / std::sqrt(sumVariance);
    const bool pass = pixels > 500 && std::abs(z) < 3.0 && largestZ < 4.5;
    std::printf("corner, %s: %d pixels, mean error %.5f = %.2f standard errors (< 3), largest "
                "pixel error %.4f = %.2f standard errors (< 4.5) %s\n",
      model == 0 ? "all-or-nothing" : "linear fall-off", pixels, sumError / pixels, z, largestError,
      largestZ, pass ? "ok" : "FAILED");
    ok &= pass;
  }
  return ok;
}
} // namespace

/// VTK's sampling rule, which the mapper follows: looking straight down on
/// f = c - z from above the volume (its top at z = 31, step 0.5), the
/// first sample lies one step past the entry, at z = 30.5. With c = 30.8
/// the isovalue 0 is crossed before it and the ray starts inside, where f
/// only grows: no hit. With c = 30.3 the crossing lies between the first
/// two samples: a hit at z = 30.3 refined, and at the sample after it
/// (z = 30.0) with no refinement steps.
bool TestSamplingRule()
{
  bool ok = true;
  struct Case
  {
    double C;
    int Refinements;
    bool Hit;
    double Z;
  };
  for (const Case& c :
    { Case{ 30.8, 8, false, 0.0 }, Case{ 30.3, 8, true, 30.3 }, Case{ 30.3, 0, true, 30.0 } })
  {
    auto volume = MakeVolume(32, 32, 32, [&](const dvec3& x) { return c.C - x.z; });
    auto camera = TopCamera(15.5, 15.5, 60.0, 8.0);
    vtkNew<vtkVarianceOcclusionParameters> parameters;
    parameters->SetNumberOfRefinementSteps(c.Refinements);
    vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
    renderer->SetInputData(volume);
    renderer->SetCamera(camera);
    renderer->SetOcclusionParameters(parameters);
    renderer->SetImageSize(8, 8);
    renderer->SetIsovalue(0.0);
    renderer->SetSampleDistance(0.5);
    renderer->ComputeRayTracedOcclusionOff();
    renderer->ComputeNeighbourhoodOcclusionOff();
    renderer->ComputeShadowVisibilityOff();
    renderer->Update();
    vtkImageData* image = renderer->GetOutput();
    int wrong = 0;
    double worst = 0.0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      const bool hit = Value(image, "HitMask", p) > 0.5;
      wrong += hit != c.Hit ? 1 : 0;
      if (hit && c.Hit)
      {
        worst =
          vtkVarianceOcclusionTest::Worse(worst, std::abs(Value(image, "HitPosition", p, 2) - c.Z));
      }
    }
    // Refined: 8 bisections of a half step leave 0.001; unrefined: exact.
    const bool pass = wrong == 0 && worst <= (c.Refinements > 0 ? 2e-3 : 1e-6);
    std::printf("sampling rule, f = %g - z, %d refinement steps: %d pixels with the wrong hit, "
                "largest |z - %g| %g %s\n",
      c.C, c.Refinements, wrong, c.Z, worst, pass ? "ok" : "FAILED");
    ok &= pass;
  }
  return ok;
}

int TestVarianceOcclusionReferenceRays(int, char*[])
{
  bool ok = true;
  ok &= TestFloor("level floor", [](const dvec3& x) { return 12.3 - x.z; });
  ok &= TestFloor("tilted floor",
    [](const dvec3& x)
    {
      const dvec3 n = glm::normalize(dvec3(0.3, -0.2, 1.0));
      return 12.3 - glm::dot(n, x - dvec3(24.0, 24.0, 0.0));
    });
  ok &= TestWell();
  ok &= TestCorner();
  ok &= TestSamplingRule();
  return ok ? 0 : 1;
}
