// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The estimators of the occluding fraction and the cone-traced occlusion,
// where theory gives the answer. The estimators are the shipped GLSL
// (VariancePass/glsl/vtkVarianceOcclusionBounds.glsl) compiled as C++; the
// answers come from the distributions and the geometry, not from them.
//  - Two materials: the four-moment upper and lower bounds, so their
//    midpoint and every blend, equal the true fraction at any threshold.
//  - Three materials: lower <= truth <= upper at any threshold, and the
//    upper bound is exact where the threshold is one of the values.
//  - Chebyshev's (Cantelli's) lower and upper bounds bracket the truth.
//  - No NaN or value outside [0, 1] for degenerate or invalid moments, and
//    the float32 bias does not round away.
//  - Cones over a flat floor of two values (the reference renderer, exact
//    neighbourhood and every four-moment estimator on the map): a plane is
//    unoccluded, so the occlusion is 0.
//  - Cones on the floor of a box's inside corner: within 0.1 (the fidelity
//    goal for the default against rays) of the analytic cosine-weighted
//    occlusion of rays (TestVarianceOcclusionReferenceRays derives it), and
//    rising toward the corner as it does.
// Every comparison fails on NaN.

#include "vtkVarianceOcclusionShaderFunctions.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkNew.h"
#include "vtkVarianceOcclusionParameters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace vtkVarianceOcclusionReferenceTest;
using vtkVarianceOcclusionTest::Worse;
namespace GLSL = vtkVarianceOcclusionGLSL;

namespace
{
/// A distribution of a few atoms on [0, 1].
struct Atoms
{
  std::vector<double> Values, Weights;

  glm::vec4 Moments() const
  {
    glm::dvec4 m(0.0);
    for (size_t i = 0; i < this->Values.size(); ++i)
    {
      const double x = this->Values[i];
      m += this->Weights[i] * glm::dvec4(x, x * x, x * x * x, x * x * x * x);
    }
    return glm::vec4(m);
  }

  double AtOrAbove(double t) const
  {
    double p = 0.0;
    for (size_t i = 0; i < this->Values.size(); ++i)
    {
      p += this->Values[i] >= t ? this->Weights[i] : 0.0;
    }
    return p;
  }

  double Nearest(double t) const
  {
    double d = 1.0;
    for (double x : this->Values)
    {
      d = std::min(d, std::abs(x - t));
    }
    return d;
  }
};

Atoms RandomAtoms(std::mt19937& random, int count, double separation)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Atoms atoms;
  while (static_cast<int>(atoms.Values.size()) < count)
  {
    const double x = unit(random);
    bool apart = true;
    for (double y : atoms.Values)
    {
      apart &= std::abs(x - y) >= separation;
    }
    if (apart)
    {
      atoms.Values.push_back(x);
    }
  }
  double sum = 0.0;
  for (int i = 0; i < count; ++i)
  {
    atoms.Weights.push_back(0.05 + unit(random));
    sum += atoms.Weights.back();
  }
  for (double& w : atoms.Weights)
  {
    w /= sum;
  }
  return atoms;
}

bool Report(const char* what, double worst, double tolerance)
{
  const bool pass = worst <= tolerance; // false for NaN
  std::printf("%-66s %.2e (<= %.0e) %s\n", what, worst, tolerance, pass ? "ok" : "FAILED");
  return pass;
}

float FourMoment(const glm::vec4& m, double t, double blend)
{
  return GLSL::vo_fourMomentEstimate(
    m, static_cast<float>(t), VO_MOMENT_BIAS_FLOAT32, static_cast<float>(blend));
}

bool TestDistributions()
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  bool ok = true;

  // Two materials: without the bias the atom the bounds place at t has no
  // weight. The bias b toward the uniform moments (VO_MOMENT_BIAS_FLOAT32)
  // leaves it a weight 1 / K(t, t), K the Christoffel function of the biased
  // moments, which falls as b / g^2 with the distance g of t from the
  // nearest material (about 27 b / g^2 at worst, in float64 as in float32):
  // the tolerance is 40 b / g^2, for thresholds at least 0.05 from both.
  const double bias = VO_MOMENT_BIAS_FLOAT32;
  double worstTwo = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Atoms two = RandomAtoms(random, 2, 0.2);
    const double t = unit(random);
    const double gap = two.Nearest(t);
    if (gap < 0.05)
    {
      continue;
    }
    const glm::vec4 m = two.Moments();
    for (double blend : { 0.0, 0.3, 0.5, 1.0 })
    {
      const double error = std::abs(FourMoment(m, t, blend) - two.AtOrAbove(t));
      worstTwo = Worse(worstTwo, error / (40.0 * bias / (gap * gap)));
    }
  }
  ok &= Report(
    "two materials: upper, lower, midpoint, blend 0.3 = truth (error / tolerance)", worstTwo, 1.0);

  // Three materials 0.2 apart: the truth lies between the bounds (float32
  // rounding is the only slack), and the upper bound is exact at each value
  // up to the bias, 40 b / 0.2^2 as above.
  double worstBracket = 0.0, worstAtValue = 0.0, worstMidpoint = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Atoms three = RandomAtoms(random, 3, 0.2);
    const glm::vec4 m = three.Moments();
    const double t = unit(random);
    const double truth = three.AtOrAbove(t);
    const double lower = FourMoment(m, t, 0.0), upper = FourMoment(m, t, 1.0);
    worstBracket = Worse(worstBracket, std::max(lower - truth, truth - upper));
    worstMidpoint = Worse(worstMidpoint, std::abs(FourMoment(m, t, 0.5) - 0.5 * (lower + upper)));
    const double value = three.Values[trial % 3];
    worstAtValue =
      Worse(worstAtValue, std::abs(FourMoment(m, value, 1.0) - three.AtOrAbove(value)));
  }
  ok &= Report("three materials: lower - truth, truth - upper", worstBracket, 1e-5);
  ok &= Report("three materials: upper bound at one of the values = truth", worstAtValue,
    40.0 * bias / (0.2 * 0.2));
  ok &= Report("three materials: midpoint = (lower + upper) / 2", worstMidpoint, 1e-5);

  // Chebyshev's (Cantelli's) bounds hold for any distribution; float32
  // rounding of the variance is the only slack.
  double worstChebyshev = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Atoms atoms = RandomAtoms(random, 1 + trial % 4, 0.05);
    const glm::vec4 m = atoms.Moments();
    const double t = unit(random);
    const double truth = atoms.AtOrAbove(t);
    const glm::vec2 m2(m.x, m.y);
    const double lower = GLSL::vo_chebyshevEstimate(m2, static_cast<float>(t), 0.0f, 0.0f, 0.0f);
    const double upper = GLSL::vo_chebyshevEstimate(m2, static_cast<float>(t), 0.0f, 0.0f, 1.0f);
    worstChebyshev = Worse(worstChebyshev, std::max(lower - truth, truth - upper));
  }
  ok &= Report("Chebyshev: lower - truth, truth - upper (any distribution)", worstChebyshev, 1e-4);

  // Degenerate and invalid moments: a finite estimate in [0, 1].
  double worstRange = 0.0;
  std::vector<glm::vec4> moments = { glm::vec4(0.0f), glm::vec4(1.0f),
    glm::vec4(0.5f, 0.25f, 0.125f, 0.0625f), glm::vec4(-1.0f, 2.0f, -3.0f, 4.0f),
    glm::vec4(0.5f, 0.1f, 0.9f, 0.0f), glm::vec4(1e-30f), glm::vec4(1e30f) };
  for (int trial = 0; trial < 20000; ++trial)
  {
    moments.emplace_back(unit(random), unit(random), unit(random), unit(random));
  }
  for (const glm::vec4& m : moments)
  {
    for (float t : { 0.0f, 0.25f, 0.5f, 1.0f, m.x, -1.0f, 2.0f })
    {
      for (float blend : { 0.0f, 0.5f, 1.0f })
      {
        const float e = GLSL::vo_fourMomentEstimate(m, t, VO_MOMENT_BIAS_FLOAT32, blend);
        const float c = GLSL::vo_chebyshevEstimate(glm::vec2(m), t, 1e-6f, 0.0f, blend);
        for (float value : { e, c })
        {
          worstRange = Worse(worstRange,
            std::isfinite(value) ? std::max(0.0, std::max(-double(value), double(value) - 1.0))
                                 : NAN);
        }
      }
    }
  }
  ok &= Report("degenerate and invalid moments: distance outside [0, 1]", worstRange, 0.0);
  const bool biasSurvives = 1.0f - VO_MOMENT_BIAS_FLOAT32 != 1.0f &&
    1.0f - VO_MOMENT_BIAS_FLOAT16 != 1.0f && glm::mix(1.0f, 0.2f, VO_MOMENT_BIAS_FLOAT32) != 1.0f;
  std::printf("%-66s %s\n", "the biases survive float32 rounding", biasSurvives ? "ok" : "FAILED");
  ok &= biasSurvives;

  // The cone layout: weights sum to 1, axes unit and in the hemisphere.
  double worstWeights = 0.0, worstAxes = 0.0;
  for (int count = 1; count <= vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones;
       ++count)
  {
    for (const glm::vec3 n : { glm::vec3(0, 0, 1), glm::vec3(0, 0, -1),
           glm::normalize(glm::vec3(0.3f, -0.8f, 0.1f)), glm::vec3(1, 0, 0) })
    {
      double sum = 0.0;
      for (int k = 0; k < count; ++k)
      {
        sum += GLSL::vo_coneWeight(k, count);
        const glm::vec3 axis = GLSL::vo_coneAxis(n, k, count);
        worstAxes = Worse(worstAxes,
          std::max(std::abs(glm::length(axis) - 1.0f), glm::dot(axis, n) > 0.0f ? 0.0f : 1.0f));
      }
      worstWeights = Worse(worstWeights, std::abs(sum - 1.0));
    }
  }
  ok &= Report("cones: |sum of weights - 1|", worstWeights, 1e-6);
  ok &= Report("cones: axes unit and above the surface", worstAxes, 1e-6);
  return ok;
}

/// The reference renderer with cone sampling and estimator on volume seen
/// by camera, four moments in its map.
vtkSmartPointer<vtkImageData> RenderCones(vtkImageData* volume, vtkCamera* camera, double isovalue,
  int estimator, bool neighbourhood = true, int cones = 6)
{
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputData(volume);
  renderer->SetCamera(camera);
  renderer->SetImageSize(24, 24);
  renderer->SetIsovalue(isovalue);
  renderer->SetSampleDistance(0.5);
  renderer->SetNumberOfRays(64);
  renderer->GetOcclusionParameters()->SetOcclusionSamplingToCones();
  renderer->GetOcclusionParameters()->SetNumberOfOcclusionCones(cones);
  renderer->GetOcclusionParameters()->SetOcclusionEstimator(estimator);
  renderer->ComputeShadowVisibilityOff();
  renderer->ComputeRayTracedOcclusionOff();
  renderer->SetComputeNeighbourhoodOcclusion(neighbourhood);
  renderer->Update();
  auto output = vtkSmartPointer<vtkImageData>::New();
  output->ShallowCopy(renderer->GetOutput());
  return output;
}

bool TestFlatFloor()
{
  // Two values, the floor's top between voxel centres 20 and 21: the
  // neighbourhood of any point above it is the Gaussian share of a
  // half-space, which the cones set aside. The cones take the trilinear
  // lookup's variance at its mean, 1/6 voxel^2; it lies between 0 and 1/4,
  // so the share at the ring's first sample (1.9 sigma above the floor,
  // weight 0.69) is off by up to Phi(-1.9 / 1.118) - Phi(-1.9 / 1.080) =
  // 0.0055, 0.0038 after the weight: the tolerance is 5e-3.
  auto volume = MakeVolume(64, 64, 64, [](const dvec3& x) { return x.z <= 20.0 ? 200.0 : 20.0; });
  auto camera = TopCamera(32.0, 32.0, 100.0, 8.0);
  bool ok = true;
  using Parameters = vtkVarianceOcclusionParameters;
  for (int estimator : { Parameters::EstimatorFourMomentUpper, Parameters::EstimatorFourMomentLower,
         Parameters::EstimatorFourMomentMidpoint })
  {
    auto image = RenderCones(volume, camera, 110.0, estimator);
    double worstMap = 0.0, worstExact = 0.0;
    int pixels = 0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      if (Value(image, "HitMask", p) < 0.5)
      {
        continue;
      }
      ++pixels;
      worstMap = Worse(worstMap, std::abs(Value(image, "MapOcclusion", p)));
      worstExact = Worse(worstExact, std::abs(Value(image, "NeighbourhoodOcclusion", p)));
    }
    char what[128];
    std::snprintf(what, sizeof(what), "flat floor, cones, %s: |map occlusion| (%d pixels)",
      Parameters::EstimatorToString(estimator), pixels);
    ok &= pixels == 24 * 24 && Report(what, worstMap, 5e-3);
    ok &= Report("flat floor, cones: |exact neighbourhood occlusion|", worstExact, 5e-3);
  }
  return ok;
}

/// MAE, mean signed error and Pearson r of the cones' map occlusion against
/// the analytic ray occlusion over the corner's floor pixels.
struct CornerFit
{
  int Pixels = 0;
  double MAE = NAN, Signed = NAN, R = NAN;
};

CornerFit FitCorner(vtkImageData* image, double h, double wallX, double wallY, double D)
{
  double sumError = 0.0, signedSum = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  CornerFit fit;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const dvec3 x = Position(image, p);
    if (Value(image, "HitMask", p) < 0.5 || std::abs(x.z - h) > 1e-3)
    {
      continue;
    }
    const double a1 = std::min(1.0, (wallX - x.x) / D), a2 = std::min(1.0, (wallY - x.y) / D);
    const double expected =
      DiskFractionBeyond(a1) + DiskFractionBeyond(a2) - DiskFractionBeyondBoth(a1, a2);
    const double measured = Value(image, "MapOcclusion", p);
    sumError += std::abs(measured - expected);
    signedSum += measured - expected;
    sx += measured;
    sy += expected;
    sxx += measured * measured;
    syy += expected * expected;
    sxy += measured * expected;
    ++fit.Pixels;
  }
  const double n = fit.Pixels;
  if (fit.Pixels > 0)
  {
    fit.MAE = sumError / n;
    fit.Signed = signedSum / n;
    fit.R = (sxy / n - sx * sy / (n * n)) /
      std::sqrt((sxx / n - sx * sx / (n * n)) * (syy / n - sy * sy / (n * n)));
  }
  return fit;
}

bool TestCorner()
{
  // The corner of TestVarianceOcclusionReferenceRays: floor z = h, walls
  // x = X and y = Y, the empty space x < X, y < Y, z > h; a smooth field, so
  // the estimators see more than two values. The rays reach the distance
  // the reference picks, (offset + 2) sigma of the last level (64 voxels);
  // the walls rise higher than that above the floor, so they act as
  // infinite, as the analytic value assumes. Cones are no exact method: a
  // few wide cones over-occlude a concave corner (a cone half blocked near
  // its apex counts as more than half), and the error shrinks as the cones
  // narrow. What must hold: the occlusion follows the analytic value's rise
  // toward the corner (r >= 0.9), 16 cones are closer than 6, and 16 come
  // within 0.1 (the fidelity goal for the default against rays).
  const double h = 10.3, wallX = 90.3, wallY = 90.3;
  auto volume = MakeVolume(112, 112, 96,
    [&](const dvec3& x) {
      return std::max({ h - x.z, x.x - wallX, x.y - wallY });
    });
  auto camera = TopCamera(80.0, 80.0, 150.0, 9.0);
  vtkNew<vtkVarianceOcclusionReferenceRenderer> automatic;
  automatic->SetInputData(volume);
  automatic->SetCamera(camera);
  automatic->SetImageSize(2, 2);
  automatic->SetIsovalue(0.0);
  automatic->ComputeRayTracedOcclusionOff();
  automatic->ComputeNeighbourhoodOcclusionOff();
  automatic->ComputeShadowVisibilityOff();
  automatic->Update();
  const double D = automatic->GetLastMaximumDistance();
  CornerFit fits[2];
  const int counts[2] = { 6, 16 };
  bool ok = true;
  for (int c = 0; c < 2; ++c)
  {
    auto image = RenderCones(volume, camera, 0.0,
      vtkVarianceOcclusionParameters::EstimatorFourMomentUpper, false, counts[c]);
    fits[c] = FitCorner(image, h, wallX, wallY, D);
    std::printf("corner, %2d cones, four-moment upper: %d floor pixels (rays' reach %.0f), MAE "
                "%.3f, mean signed error %+.3f, r %.3f\n",
      counts[c], fits[c].Pixels, D, fits[c].MAE, fits[c].Signed, fits[c].R);
    ok &= fits[c].Pixels > 300;
  }
  ok &= Report("corner, 6 cones: 1 - Pearson r against the analytic rays", 1.0 - fits[0].R, 0.1);
  ok &= Report("corner: MAE of 16 cones - MAE of 6 cones", fits[1].MAE - fits[0].MAE, 0.0);
  ok &= Report("corner, 16 cones: MAE against the analytic rays", fits[1].MAE, 0.1);
  return ok;
}
} // namespace

int TestVarianceOcclusionEstimators(int, char*[])
{
  bool ok = TestDistributions();
  ok &= TestFlatFloor();
  ok &= TestCorner();
  return ok ? 0 : 1;
}
