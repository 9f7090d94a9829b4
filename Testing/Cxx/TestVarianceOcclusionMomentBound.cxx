// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The four-moment (Hamburger) bound against distributions whose answer is
// known, in the CPU version that mirrors the GLSL (the shader itself is
// compared with it pixel by pixel in TestVarianceOcclusionMapperHalfSpace):
// - two materials, threshold at the upper one: the occluding fraction
//   exactly, as Chebyshev's bound also gives;
// - three materials, threshold at the middle one, where Chebyshev's bound
//   is loose: the fraction at or above it exactly;
// - random mixtures and thresholds: never below the true fraction (it is
//   a bound) and never above Chebyshev's (it uses more of the moments).
// - float16 maps of uniform regions whose values are not half floats, with
//   the threshold 5% above the value: nothing occludes, and the estimate
//   must say so (at most 0.02). Rounding leaves E[x^2] - E[x]^2 at up to
//   1e-4 there, which without the noise allowance reads as spread.
// The functions are the shipped GLSL compiled as C++, in float32 as on the
// GPU. Every comparison fails on NaN: a NaN worst error stays NaN (Worse),
// and counts test that a value is inside its range rather than outside.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestOracle.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkVarianceOcclusionMap.h"

#include <glm/gtc/packing.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
struct Distribution
{
  std::vector<float> Atoms, Weights;
  glm::vec4 Moments() const
  {
    glm::dvec4 m(0.0);
    for (size_t i = 0; i < this->Atoms.size(); ++i)
    {
      const double x = this->Atoms[i];
      m += double(this->Weights[i]) * glm::dvec4(x, x * x, x * x * x, x * x * x * x);
    }
    return glm::vec4(m);
  }
  float AtOrAbove(float t) const
  {
    float sum = 0.0f;
    for (size_t i = 0; i < this->Atoms.size(); ++i)
    {
      sum += this->Atoms[i] >= t ? this->Weights[i] : 0.0f;
    }
    return sum;
  }
};
using vtkVarianceOcclusionTest::Worse;
} // namespace

int TestVarianceOcclusionMomentBound(int, char*[])
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  double worstTwo = 0.0, worstThree = 0.0, chebyshevThree = 0.0;
  int invalid = 0, looser = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    // Two materials, 0.15 apart at least.
    const float d1 = 0.7f * unit(random), d2 = d1 + 0.15f + (0.85f - d1) * unit(random);
    const float p = 0.02f + 0.96f * unit(random);
    const Distribution two{ { d1, d2 }, { 1.0f - p, p } };
    worstTwo =
      Worse(worstTwo, double(std::abs(vtkVarianceOcclusionTest::Hamburger(two.Moments(), d2) - p)));

    // Three materials, threshold at the middle one.
    const float a = 0.3f * unit(random), b = a + 0.15f + 0.2f * unit(random),
                c = b + 0.15f + (0.85f - b) * unit(random);
    const float wa = 0.1f + 0.5f * unit(random), wb = (1.0f - wa) * (0.2f + 0.6f * unit(random));
    const Distribution three{ { a, b, c }, { wa, wb, 1.0f - wa - wb } };
    const glm::vec4 m3 = three.Moments();
    worstThree = Worse(worstThree,
      double(std::abs(vtkVarianceOcclusionTest::Hamburger(m3, b) - three.AtOrAbove(b))));
    chebyshevThree = Worse(chebyshevThree,
      double(vtkVarianceOcclusionTest::Chebyshev(glm::vec2(m3), b) - three.AtOrAbove(b)));

    // Ten random atoms, a random threshold.
    Distribution mixture;
    float total = 0.0f;
    for (int i = 0; i < 10; ++i)
    {
      mixture.Atoms.push_back(unit(random));
      mixture.Weights.push_back(unit(random));
      total += mixture.Weights.back();
    }
    for (float& w : mixture.Weights)
    {
      w /= total;
    }
    const float t = 0.05f + 0.9f * unit(random);
    const glm::vec4 m = mixture.Moments();
    const float bound = vtkVarianceOcclusionTest::Hamburger(m, t);
    invalid += bound >= mixture.AtOrAbove(t) - 2e-3f ? 0 : 1;
    looser += bound <= vtkVarianceOcclusionTest::Chebyshev(glm::vec2(m), t) + 2e-3f ? 0 : 1;
  }
  // A single material (no variance at all, as in empty space or solid
  // material): finite, and right wherever the threshold is not at it.
  int constantWrong = 0, notFinite = 0;
  for (float c = 0.0f; c <= 1.0f; c += 0.05f)
  {
    for (float t = 0.025f; t < 1.0f; t += 0.05f)
    {
      const Distribution one{ { c }, { 1.0f } };
      const float bound = vtkVarianceOcclusionTest::Hamburger(one.Moments(), t);
      notFinite += std::isfinite(bound) ? 0 : 1;
      constantWrong += std::abs(bound - one.AtOrAbove(t)) <= 0.02f ? 0 : 1;
    }
  }
  std::printf("single materials: %d wrong, %d not finite, of 420\n", constantWrong, notFinite);

  // Uniform regions of 40 values in [0, 200] (few of them half floats),
  // the range's ends in two far corners, threshold 5% above the value.
  float uniformOcclusion = 0.0f, withoutAllowance = 0.0f;
  for (int k = 0; k < 40; ++k)
  {
    const float value = 40.3f + 3.37f * k;
    vtkNew<vtkImageData> uniform;
    uniform->SetDimensions(24, 24, 24);
    uniform->AllocateScalars(VTK_FLOAT, 1);
    float* values = static_cast<float*>(uniform->GetScalarPointer());
    std::fill_n(values, 24 * 24 * 24, value);
    values[0] = 0.0f;
    values[24 * 24 * 24 - 1] = 200.0f;
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputData(uniform);
    map->SetStorageTypeToFloat16();
    map->Update();
    vtkDataArray* moments = map->GetLevel(0)->GetPointData()->GetArray("Moments");
    int levelDims[3];
    map->GetLevel(0)->GetDimensions(levelDims);
    const vtkIdType centre =
      (vtkIdType(levelDims[2] / 2) * levelDims[1] + levelDims[1] / 2) * levelDims[0] +
      levelDims[0] / 2;
    const glm::vec2 m(
      glm::unpackHalf1x16(static_cast<glm::uint16>(moments->GetComponent(centre, 0))),
      glm::unpackHalf1x16(static_cast<glm::uint16>(moments->GetComponent(centre, 1))));
    const float t = (1.05f * value - float(map->GetScalarShift())) * float(map->GetScalarScale());
    const float halfNoise = 3.0f * 0.00048828125f;
    uniformOcclusion =
      float(Worse(uniformOcclusion, vtkVarianceOcclusionTest::Chebyshev(m, t, halfNoise)));
    withoutAllowance =
      float(Worse(withoutAllowance, vtkVarianceOcclusionTest::Chebyshev(m, t, 0.0f)));
  }
  std::printf("float16 uniform regions: worst occlusion %.4f (%.4f without the noise allowance)\n",
    uniformOcclusion, withoutAllowance);
  std::printf("two materials: worst error %.2e; three materials: worst error %.2e (Chebyshev's "
              "bound up to %.3f too high); random mixtures: %d below the truth, %d looser than "
              "Chebyshev, of 2000\n",
    worstTwo, worstThree, chebyshevThree, invalid, looser);
  return (constantWrong == 0 && notFinite == 0 && worstTwo < 2e-3 && worstThree < 2e-3 &&
           chebyshevThree > 0.1 && invalid == 0 && looser == 0 && uniformOcclusion <= 0.02f)
    ? 0
    : 1;
}
