// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionReferenceRenderer.h"

#include "vtkVarianceOcclusionCutRule.h"
#include "vtkVarianceOcclusionMapInputs.h"
#include "vtkVarianceOcclusionShaderFunctions.h"

#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVolumeProperty.h"

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionReferenceRenderer);
vtkCxxSetObjectMacro(vtkVarianceOcclusionReferenceRenderer, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkVarianceOcclusionReferenceRenderer, OcclusionMap, vtkVarianceOcclusionMap);
vtkCxxSetObjectMacro(vtkVarianceOcclusionReferenceRenderer, ClippingPlanes, vtkPlaneCollection);
vtkCxxSetObjectMacro(vtkVarianceOcclusionReferenceRenderer, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkVarianceOcclusionReferenceRenderer, OpacityMap, vtkVarianceOcclusionMap);

namespace
{
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

constexpr int BrickSize = 4;

/// The trilinear cell of continuous index c in a grid of n samples, clamped
/// to the grid: samples i0 and i1 with weights 1 - f and f.
struct Cell1D
{
  int I0, I1;
  double F;
};

Cell1D ClampedCell(double c, int n)
{
  Cell1D cell;
  const double x = std::min(static_cast<double>(n - 1), std::max(0.0, c));
  int i = static_cast<int>(std::floor(x));
  i = std::max(0, std::min(i, n - 2));
  cell.I0 = i;
  cell.I1 = std::min(i + 1, n - 1);
  cell.F = n > 1 ? x - i : 0.0;
  return cell;
}

/// The trilinear cell of continuous index c, unclamped: indices outside the
/// grid read as the border (see MapLevel::Fetch). Far outside, both are.
Cell1D BorderCell(double c)
{
  Cell1D cell;
  const double x = std::min(1e9, std::max(-1e9, c));
  const int i = static_cast<int>(std::floor(x));
  cell.I0 = i;
  cell.I1 = i + 1;
  cell.F = x - i;
  return cell;
}

/// Component 0 of the input as float (like a 3-D texture), with the blocks'
/// value ranges for the neighbourhood sums.
struct Field
{
  std::vector<float> Values;
  int Dims[3] = { 0, 0, 0 };
  dvec3 Origin{ 0.0 }, Spacing{ 1.0 };
  dvec3 Lower{ 0.0 }, Upper{ 0.0 };
  int Bricks[3] = { 0, 0, 0 };
  std::vector<float> BrickMin, BrickMax;

  float At(int i, int j, int k) const
  {
    return this->Values[(static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i];
  }

  double Sample(const dvec3& p) const
  {
    const dvec3 c = (p - this->Origin) / this->Spacing;
    const Cell1D x = ClampedCell(c.x, this->Dims[0]);
    const Cell1D y = ClampedCell(c.y, this->Dims[1]);
    const Cell1D z = ClampedCell(c.z, this->Dims[2]);
    auto row = [&](int j, int k)
    { return (1.0 - x.F) * this->At(x.I0, j, k) + x.F * this->At(x.I1, j, k); };
    const double v0 = (1.0 - y.F) * row(y.I0, z.I0) + y.F * row(y.I1, z.I0);
    const double v1 = (1.0 - y.F) * row(y.I0, z.I1) + y.F * row(y.I1, z.I1);
    return (1.0 - z.F) * v0 + z.F * v1;
  }

  dvec3 Gradient(const dvec3& p) const
  {
    dvec3 g;
    for (int a = 0; a < 3; ++a)
    {
      dvec3 h(0.0);
      h[a] = this->Spacing[a];
      g[a] = (this->Sample(p + h) - this->Sample(p - h)) / (2.0 * this->Spacing[a]);
    }
    return g;
  }

  bool Inside(const dvec3& p) const
  {
    return glm::all(glm::greaterThanEqual(p, this->Lower)) &&
      glm::all(glm::lessThanEqual(p, this->Upper));
  }

  /// Clips the ray o + t d, t in [t0, t1], to the bounds. False if it misses.
  bool Clip(const dvec3& o, const dvec3& d, double& t0, double& t1) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (d[a] == 0.0)
      {
        if (o[a] < this->Lower[a] || o[a] > this->Upper[a])
        {
          return false;
        }
        continue;
      }
      double ta = (this->Lower[a] - o[a]) / d[a];
      double tb = (this->Upper[a] - o[a]) / d[a];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1;
  }

  void BuildBricks()
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Bricks[a] = (this->Dims[a] + BrickSize - 1) / BrickSize;
    }
    const size_t count = static_cast<size_t>(this->Bricks[0]) * this->Bricks[1] * this->Bricks[2];
    this->BrickMin.assign(count, std::numeric_limits<float>::max());
    this->BrickMax.assign(count, std::numeric_limits<float>::lowest());
    vtkSMPTools::For(0, this->Bricks[2],
      [this](vtkIdType begin, vtkIdType end)
      {
        for (int bz = static_cast<int>(begin); bz < end; ++bz)
        {
          for (int k = bz * BrickSize; k < std::min(this->Dims[2], (bz + 1) * BrickSize); ++k)
          {
            for (int j = 0; j < this->Dims[1]; ++j)
            {
              const size_t rowBrick =
                (static_cast<size_t>(bz) * this->Bricks[1] + j / BrickSize) * this->Bricks[0];
              for (int i = 0; i < this->Dims[0]; ++i)
              {
                const float v = this->At(i, j, k);
                const size_t b = rowBrick + i / BrickSize;
                this->BrickMin[b] = std::min(this->BrickMin[b], v);
                this->BrickMax[b] = std::max(this->BrickMax[b], v);
              }
            }
          }
        }
      });
  }
};

/// One level of the map, sampled like the mapper's linear-filtered,
/// clamp-to-border texture: zero moments (nothing) beyond the border.
struct MapLevel
{
  const float* Float32 = nullptr;
  const unsigned short* Float16 = nullptr;
  int Components = 2;
  int Dims[3] = { 1, 1, 1 };
  dvec3 Origin{ 0.0 }, Spacing{ 1.0 };
  double Sigma = 0.0;

  dvec4 Fetch(int i, int j, int k) const
  {
    if (i < 0 || j < 0 || k < 0 || i >= this->Dims[0] || j >= this->Dims[1] || k >= this->Dims[2])
    {
      return dvec4(0.0);
    }
    const size_t index =
      ((static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i) * this->Components;
    dvec4 m(0.0);
    for (int c = 0; c < std::min(this->Components, 4); ++c)
    {
      m[c] =
        this->Float32 ? this->Float32[index + c] : glm::unpackHalf1x16(this->Float16[index + c]);
    }
    return m;
  }

  dvec3 ContinuousIndex(const dvec3& q) const { return (q - this->Origin) / this->Spacing; }

  /// (M1 .. M4) at world point q: texture(level, q), 0 past the border.
  dvec4 Sample(const dvec3& q) const
  {
    const dvec3 c = this->ContinuousIndex(q);
    const Cell1D x = BorderCell(c.x);
    const Cell1D y = BorderCell(c.y);
    const Cell1D z = BorderCell(c.z);
    auto row = [&](int j, int k)
    { return (1.0 - x.F) * this->Fetch(x.I0, j, k) + x.F * this->Fetch(x.I1, j, k); };
    const dvec4 m0 = (1.0 - y.F) * row(y.I0, z.I0) + y.F * row(y.I1, z.I0);
    const dvec4 m1 = (1.0 - y.F) * row(y.I0, z.I1) + y.F * row(y.I1, z.I1);
    return (1.0 - z.F) * m0 + z.F * m1;
  }
};

/// The linear map from the input's samples along one axis to one level's
/// samples along it: the start halvings, then per level a halving (after
/// level 0) and the level's blur, with clamped borders. Row r holds the
/// weights of input samples First[r] .. First[r] + Rows[r].size() - 1.
struct Operator1D
{
  std::vector<int> First;
  std::vector<std::vector<double>> Rows;
};

/// Applies the halving prefilter (taps 2o-1, 2o, 2o+1 clamped, weights
/// 1/4, 1/2, 1/4) to the rows of a dense matrix of m rows.
std::vector<std::vector<double>> Halve(const std::vector<std::vector<double>>& in)
{
  const int m = static_cast<int>(in.size());
  const int mo = (m - 1) / 2 + 1;
  const size_t n = in[0].size();
  std::vector<std::vector<double>> out(mo, std::vector<double>(n, 0.0));
  for (int o = 0; o < mo; ++o)
  {
    const int taps[3] = { std::max(0, 2 * o - 1), 2 * o, std::min(m - 1, 2 * o + 1) };
    const double weights[3] = { 0.25, 0.5, 0.25 };
    for (int t = 0; t < 3; ++t)
    {
      for (size_t c = 0; c < n; ++c)
      {
        out[o][c] += weights[t] * in[taps[t]][c];
      }
    }
  }
  return out;
}

std::vector<std::vector<double>> Blur(
  const std::vector<std::vector<double>>& in, const std::vector<double>& kernel)
{
  const int m = static_cast<int>(in.size());
  const int r = static_cast<int>(kernel.size() / 2);
  const size_t n = in[0].size();
  std::vector<std::vector<double>> out(m, std::vector<double>(n, 0.0));
  for (int i = 0; i < m; ++i)
  {
    for (int t = 0; t < static_cast<int>(kernel.size()); ++t)
    {
      const int s = std::min(m - 1, std::max(0, i + t - r));
      for (size_t c = 0; c < n; ++c)
      {
        out[i][c] += kernel[t] * in[s][c];
      }
    }
  }
  return out;
}

/// The operators of levels 0 .. levels-1 along one axis of n input samples.
std::vector<Operator1D> BuildOperators(vtkVarianceOcclusionMap* map, int axis, int n, int levels)
{
  std::vector<std::vector<double>> matrix(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i)
  {
    matrix[i][i] = 1.0;
  }
  for (int s = 0; s < map->GetStartLevel(); ++s)
  {
    matrix = Halve(matrix);
  }
  std::vector<Operator1D> operators(levels);
  for (int level = 0; level < levels; ++level)
  {
    if (level > 0)
    {
      matrix = Halve(matrix);
    }
    double weights[256];
    const int length = std::min(256, map->GetLevelKernel(level, axis, weights, 256));
    matrix = Blur(matrix, std::vector<double>(weights, weights + std::max(1, length)));
    Operator1D& op = operators[level];
    op.First.resize(matrix.size());
    op.Rows.resize(matrix.size());
    for (size_t r = 0; r < matrix.size(); ++r)
    {
      int first = 0, last = n - 1;
      while (first < last && matrix[r][first] == 0.0)
      {
        ++first;
      }
      while (last > first && matrix[r][last] == 0.0)
      {
        --last;
      }
      op.First[r] = first;
      op.Rows[r].assign(matrix[r].begin() + first, matrix[r].begin() + last + 1);
    }
  }
  return operators;
}

/// Per-thread buffers of the neighbourhood sums.
struct NeighbourhoodScratch
{
  std::vector<double> Weights[3];
  std::vector<double> BrickWeights[3];
};

/// Small, fast, good-enough generator (SplitMix64) for the ray directions.
struct Random
{
  std::uint64_t State;
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0); }
};

/// A vtkPiecewiseFunction's nodes, evaluated as it evaluates them (linear
/// between nodes, with midpoint and sharpness), read-only for the threads.
struct OpacityCurve
{
  struct Node
  {
    double X, Y, Midpoint, Sharpness;
  };
  std::vector<Node> Nodes;
  bool Clamping = true;

  void Copy(vtkPiecewiseFunction* function)
  {
    this->Nodes.clear();
    this->Clamping = function->GetClamping() != 0;
    for (int i = 0; i < function->GetSize(); ++i)
    {
      double node[4];
      function->GetNodeValue(i, node);
      this->Nodes.push_back({ node[0], node[1], node[2], node[3] });
    }
    std::sort(this->Nodes.begin(), this->Nodes.end(),
      [](const Node& a, const Node& b) { return a.X < b.X; });
  }

  double Evaluate(double x) const
  {
    if (this->Nodes.empty() || !(x == x))
    {
      return 0.0;
    }
    double value;
    if (x <= this->Nodes.front().X)
    {
      value = this->Clamping || x == this->Nodes.front().X ? this->Nodes.front().Y : 0.0;
    }
    else if (x >= this->Nodes.back().X)
    {
      value = this->Clamping || x == this->Nodes.back().X ? this->Nodes.back().Y : 0.0;
    }
    else
    {
      size_t i = 1;
      while (this->Nodes[i].X < x)
      {
        ++i;
      }
      const Node& a = this->Nodes[i - 1];
      const Node& b = this->Nodes[i];
      const double width = b.X - a.X;
      double u = width > 0.0 ? (x - a.X) / width : 1.0;
      // vtkPiecewiseFunction::GetTable's curve between two nodes.
      const double midpoint = std::min(0.99999, std::max(0.00001, a.Midpoint));
      u = u < midpoint ? 0.5 * u / midpoint : 0.5 + 0.5 * (u - midpoint) / (1.0 - midpoint);
      if (a.Sharpness > 0.99)
      {
        value = u < 0.5 ? a.Y : b.Y;
      }
      else if (a.Sharpness < 0.01)
      {
        value = (1.0 - u) * a.Y + u * b.Y;
      }
      else
      {
        if (u < 0.5)
        {
          u = 0.5 * std::pow(u * 2.0, 1.0 + 10.0 * a.Sharpness);
        }
        else if (u > 0.5)
        {
          u = 1.0 - 0.5 * std::pow((1.0 - u) * 2.0, 1.0 + 10.0 * a.Sharpness);
        }
        const double ss = u * u, sss = ss * u;
        const double h1 = 2.0 * sss - 3.0 * ss + 1.0;
        const double h2 = -2.0 * sss + 3.0 * ss;
        const double h3 = sss - 2.0 * ss + u;
        const double h4 = sss - ss;
        const double slope = b.Y - a.Y;
        const double t = (1.0 - a.Sharpness) * slope;
        value = h1 * a.Y + h2 * b.Y + h3 * t + h4 * t;
        value = std::min(std::max(a.Y, b.Y), std::max(std::min(a.Y, b.Y), value));
      }
    }
    return std::min(1.0, std::max(0.0, value));
  }
};

/// VTK's corrected opacity of a step of one length as a function of the
/// value, tabulated finely (the truth rays' inner loop): linear between
/// entries, exact except within one entry of a node of the function.
struct AlphaTable
{
  std::vector<double> Values;
  double Low = 0.0, Scale = 0.0;

  void Build(const OpacityCurve& curve, double low, double high, double exponent)
  {
    constexpr int size = 16384;
    this->Values.resize(size);
    this->Low = low;
    this->Scale = high > low ? (size - 1) / (high - low) : 0.0;
    for (int i = 0; i < size; ++i)
    {
      const double a = curve.Evaluate(low + (high - low) * i / (size - 1.0));
      this->Values[i] = a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, exponent);
    }
  }

  double operator()(double s) const
  {
    const double x = std::min(
      static_cast<double>(this->Values.size() - 1), std::max(0.0, (s - this->Low) * this->Scale));
    const size_t i = std::min(static_cast<size_t>(x), this->Values.size() - 2);
    const double f = x - static_cast<double>(i);
    return this->Values[i] + f * (this->Values[i + 1] - this->Values[i]);
  }
};

/// Everything RequestData computes per pixel, shared by the threads.
struct Renderer
{
  const Field* Volume = nullptr;
  /// What occludes and shadows: Volume, or Volume with the cut-away space at
  /// the lowest value.
  const Field* Occluder = nullptr;
  /// Clipping planes, kept where dot(xyz, p) + w >= 0, and VTK's cropping.
  std::vector<dvec4> Planes;
  bool Cropping = false;
  double Crop[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  int CropFlags = 0;

  bool Cropped(const dvec3& p) const
  {
    return this->Cropping && vtkVarianceOcclusionIsCropped(this->Crop, this->CropFlags, &p.x);
  }

  bool Visible(const dvec3& p) const
  {
    return !vtkVarianceOcclusionIsClipped(
             this->Planes.data(), static_cast<int>(this->Planes.size()), &p.x) &&
      !this->Cropped(p);
  }

  /// Narrows [t0, t1] of o + t d to the clipping planes' kept side.
  bool ClipToPlanes(const dvec3& o, const dvec3& d, double& t0, double& t1) const
  {
    for (const dvec4& plane : this->Planes)
    {
      const double s = glm::dot(dvec3(plane), o) + plane.w;
      const double dn = glm::dot(dvec3(plane), d);
      if (dn > 0.0)
      {
        t0 = std::max(t0, -s / dn);
      }
      else if (dn < 0.0)
      {
        t1 = std::min(t1, -s / dn);
      }
      else if (s < 0.0)
      {
        return false;
      }
    }
    return t0 <= t1;
  }
  std::vector<MapLevel> Levels;
  std::vector<Operator1D> Operators[3]; // [axis][level]
  double InverseMatrix[16];
  int Width = 0, Height = 0;
  dvec3 CameraPosition{ 0.0 };
  dvec3 ViewDirection{ 0.0, 0.0, -1.0 };
  bool Parallel = false;

  double Isovalue = 0.0;
  double Step = 1.0;
  int Refinements = 8;
  int Rays = 256;
  double MaximumDistance = 1.0;
  int Model = 0;
  dvec3 LightDirection{ 0.0, 0.0, 1.0 };
  dvec3 LightPosition{ 0.0 };
  bool Positional = false;
  double OffsetScale = 2.0;
  int Combine = 0;
  int ThresholdMode = 0;
  double FixedThreshold = 0.0;
  bool ViewDependent = false;
  double MinimumVariance = 1e-6;
  int Estimator = 0;
  double UpperWeight = 1.0;
  int Sampling = 0;
  int Cones = 6;
  double Lift = 0.01;
  double Shift = 0.0, Scale = 1.0;
  std::uint64_t Seed = 0;
  bool DoRays = true, DoNeighbourhood = true, DoShadow = true;

  float* HitMask = nullptr;
  float* HitPosition = nullptr;
  float* Normal = nullptr;
  float* MapOcclusion = nullptr;
  float* RayTraced = nullptr;
  float* Neighbourhood = nullptr;
  float* Shadow = nullptr;

  // The composite blend mode.
  bool Composite = false;
  OpacityCurve Opacity;
  /// The mapper's 1024-entry tables over [TableLow, TableHigh]: its
  /// unweighted opacity (the shader's transfer.a) and the color.
  std::vector<float> TableAlpha;
  std::vector<float> TableColor;
  double TableLow = 0.0, TableHigh = 1.0;
  double UnitDistance = 1.0;
  AlphaTable RayAlpha;    // per segment of the occlusion rays
  AlphaTable ShadowAlpha; // per step of the shadow rays
  int CompositeThresholdMode = 0;
  double CompositeThreshold = 0.0; // data units, +inf: nothing occludes
  bool OpacityModel = false;
  bool Shade = false;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10.0;
  double OcclusionStrength = 1.0, ShadowStrength = 1.0;
  bool OpacityWeightedShadows = true;
  bool LayerEntry = false;  // CompositeLayerEntryOcclusion
  bool SoftShadows = false; // the light's area sampled, of angular size LightSize
  double LightSize = 0.1;
  float* Alpha = nullptr;
  float* MapOnly = nullptr;
  float* RaysOnly = nullptr;
  float* ShadowOnly = nullptr;
  float* SurfaceVisibility = nullptr;
  float* SurfaceShadowVisibility = nullptr;
  float* Color = nullptr;
  float* ColorUnoccluded = nullptr;

  mutable vtkSMPThreadLocal<NeighbourhoodScratch> Scratch;

  dvec3 Unproject(double x, double y, double z) const
  {
    const double* m = this->InverseMatrix;
    const dvec4 h(m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7],
      m[8] * x + m[9] * y + m[10] * z + m[11], m[12] * x + m[13] * y + m[14] * z + m[15]);
    return dvec3(h) / h.w;
  }

  /// Bisection of [a, b] along o + t d, f(a) < iso <= f(b): the final midpoint.
  /// Bisects [a, b], keeping the half whose far end lies on the other side
  /// of the isovalue than a (inside: f >= Isovalue).
  double Refine(
    const Field& field, const dvec3& o, const dvec3& d, double a, double b, bool insideAtA) const
  {
    for (int s = 0; s < this->Refinements; ++s)
    {
      const double middle = 0.5 * (a + b);
      if ((field.Sample(o + middle * d) >= this->Isovalue) != insideAtA)
      {
        b = middle;
      }
      else
      {
        a = middle;
      }
    }
    return 0.5 * (a + b);
  }

  /// Distance along the unit direction d from p to where the ray first enters
  /// the isosurface, at most maximum, or -1 if it does not.
  double FirstEntry(const dvec3& p, const dvec3& d, double maximum) const
  {
    // p lies in the bounds (up to rounding): only the exit matters.
    double t0 = 0.0, t1 = maximum;
    const Field& field = *this->Occluder;
    if (!field.Clip(p, d, t0, t1))
    {
      return -1.0;
    }
    bool inside = field.Sample(p) >= this->Isovalue;
    for (int k = 1;; ++k)
    {
      const double t = k * this->Step;
      if (t > t1)
      {
        return -1.0;
      }
      const bool now = field.Sample(p + t * d) >= this->Isovalue;
      if (now && !inside)
      {
        return this->Refine(field, p, d, t - this->Step, t, false);
      }
      inside = now;
    }
  }

  /// Orthonormal tangents of a unit vector n (Duff et al. 2017).
  static void Basis(const dvec3& n, dvec3& t, dvec3& b)
  {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double c = n.x * n.y * a;
    t = dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = dvec3(c, sign + n.y * n.y * a, -n.y);
  }

  double RayTracedOcclusion(const dvec3& p, const dvec3& n, vtkIdType pixel) const
  {
    Random random(
      this->Seed * 0x100000001b3ULL + static_cast<std::uint64_t>(pixel) * 0x9e3779b9ULL + 1);
    random.Next();
    dvec3 tangent, bitangent;
    Basis(n, tangent, bitangent);
    const dvec3 origin = p + this->Lift * n;
    double occluded = 0.0;
    for (int r = 0; r < this->Rays; ++r)
    {
      // Cosine-weighted: uniform on the unit disk, lifted to the hemisphere.
      const double u1 = random.Uniform(), u2 = random.Uniform();
      const double radius = std::sqrt(u1), phi = 2.0 * glm::pi<double>() * u2;
      const double z = std::sqrt(std::max(0.0, 1.0 - u1));
      const dvec3 d = glm::normalize(
        radius * std::cos(phi) * tangent + radius * std::sin(phi) * bitangent + z * n);
      const double s = this->FirstEntry(origin, d, this->MaximumDistance);
      if (s >= 0.0)
      {
        occluded += this->Model == vtkVarianceOcclusionReferenceRenderer::AllOrNothing
          ? 1.0
          : glm::clamp(1.0 - s / this->MaximumDistance, 0.0, 1.0);
      }
    }
    return occluded / this->Rays;
  }

  /// Half a voxel along n (half the spacing when it is isotropic).
  double HalfVoxelAlong(const dvec3& n) const
  {
    return 0.5 / glm::max(glm::length(n / this->Volume->Spacing), 1e-300);
  }

  /// q moved one voxel along n: where the shader's shadow rays start.
  dvec3 OneVoxelOut(const dvec3& q, const dvec3& n) const
  {
    return q + n * (2.0 * this->HalfVoxelAlong(n));
  }

  /// Sum over the voxels of the level's filter weights at q of [value >= t].
  double NeighbourhoodLevel(int level, const dvec3& q, double t) const
  {
    NeighbourhoodScratch& scratch = this->Scratch.Local();
    const Field& v = *this->Occluder;
    const dvec3 c = this->Levels[level].ContinuousIndex(q);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      // Level voxels past the border weigh nothing, as the map's
      // clamp-to-border texture reads zero moments there.
      const Operator1D& op = this->Operators[a][level];
      const int n = static_cast<int>(op.First.size());
      const Cell1D cell = BorderCell(c[a]);
      std::vector<double>& w = scratch.Weights[a];
      w.assign(v.Dims[a], 0.0);
      lo[a] = v.Dims[a];
      hi[a] = -1;
      const int corners[2] = { cell.I0, cell.I1 };
      const double weights[2] = { 1.0 - cell.F, cell.F };
      for (int corner = 0; corner < 2; ++corner)
      {
        const int j = corners[corner];
        if (j < 0 || j >= n || weights[corner] == 0.0)
        {
          continue;
        }
        const int first = op.First[j];
        const int last = first + static_cast<int>(op.Rows[j].size()) - 1;
        lo[a] = std::min(lo[a], first);
        hi[a] = std::max(hi[a], last);
        for (int i = first; i <= last; ++i)
        {
          w[i] += weights[corner] * op.Rows[j][i - first];
        }
      }
      if (hi[a] < lo[a])
      {
        return 0.0;
      }
      std::vector<double>& bw = scratch.BrickWeights[a];
      bw.assign(v.Bricks[a], 0.0);
      for (int i = lo[a]; i <= hi[a]; ++i)
      {
        bw[i / BrickSize] += w[i];
      }
    }
    const std::vector<double>& wx = scratch.Weights[0];
    const std::vector<double>& wy = scratch.Weights[1];
    const std::vector<double>& wz = scratch.Weights[2];
    const std::vector<double>& bwx = scratch.BrickWeights[0];
    const std::vector<double>& bwy = scratch.BrickWeights[1];
    const std::vector<double>& bwz = scratch.BrickWeights[2];
    double sum = 0.0;
    for (int bz = lo[2] / BrickSize; bz <= hi[2] / BrickSize; ++bz)
    {
      if (bwz[bz] == 0.0)
      {
        continue;
      }
      for (int by = lo[1] / BrickSize; by <= hi[1] / BrickSize; ++by)
      {
        const double wzy = bwz[bz] * bwy[by];
        if (wzy == 0.0)
        {
          continue;
        }
        const size_t rowBrick = (static_cast<size_t>(bz) * v.Bricks[1] + by) * v.Bricks[0];
        for (int bx = lo[0] / BrickSize; bx <= hi[0] / BrickSize; ++bx)
        {
          const size_t b = rowBrick + bx;
          if (v.BrickMin[b] >= t)
          {
            sum += wzy * bwx[bx]; // all occluding
          }
          else if (v.BrickMax[b] >= t && bwx[bx] != 0.0)
          {
            // Mixed block: voxel by voxel.
            const int i0 = std::max(lo[0], bx * BrickSize);
            const int i1 = std::min(hi[0], bx * BrickSize + BrickSize - 1);
            const int j0 = std::max(lo[1], by * BrickSize);
            const int j1 = std::min(hi[1], by * BrickSize + BrickSize - 1);
            const int k0 = std::max(lo[2], bz * BrickSize);
            const int k1 = std::min(hi[2], bz * BrickSize + BrickSize - 1);
            for (int k = k0; k <= k1; ++k)
            {
              for (int j = j0; j <= j1; ++j)
              {
                const double wkj = wz[k] * wy[j];
                const float* row =
                  v.Values.data() + (static_cast<size_t>(k) * v.Dims[1] + j) * v.Dims[0];
                double rowSum = 0.0;
                for (int i = i0; i <= i1; ++i)
                {
                  rowSum += row[i] >= t ? wx[i] : 0.0;
                }
                sum += wkj * rowSum;
              }
            }
          }
        }
      }
    }
    return glm::clamp(sum, 0.0, 1.0);
  }

  /// Hard shadow: 1 where the light is visible from p.
  /// The unit direction from p toward the light and the light's distance
  /// (infinite for a directional light); false where p is at the light.
  bool TowardLight(const dvec3& p, dvec3& toLight, double& distance) const
  {
    toLight = this->LightDirection;
    distance = std::numeric_limits<double>::infinity();
    if (this->Positional)
    {
      toLight = this->LightPosition - p;
      distance = glm::length(toLight);
      if (!(distance > 0.0))
      {
        return false;
      }
      toLight /= distance;
    }
    return true;
  }

  double ShadowVisibility(const dvec3& p, const dvec3& n) const
  {
    dvec3 toLight;
    double distance;
    if (!this->TowardLight(p, toLight, distance))
    {
      return 1.0;
    }
    if (glm::dot(n, toLight) <= 0.0)
    {
      return 0.0; // the surface faces away from the light
    }
    return this->FirstEntry(p + this->Lift * n, toLight, distance) >= 0.0 ? 0.0 : 1.0;
  }

  /// The mapper's table at value s, read as a linear-filtered texture.
  double TableLookup(const std::vector<float>& table, int components, int c, double s) const
  {
    const int size = static_cast<int>(table.size()) / components;
    const double u = glm::clamp(
      (s - this->TableLow) / std::max(this->TableHigh - this->TableLow, 1e-30), 0.0, 1.0);
    const double x = glm::clamp(u * size - 0.5, 0.0, static_cast<double>(size - 1));
    const int i = std::min(static_cast<int>(x), size - 2);
    const double f = x - i;
    return (1.0 - f) * table[components * i + c] + f * table[components * (i + 1) + c];
  }

  /// The estimate of level's occluding fraction at q, as vo_estimate; with
  /// the opacity model, meanSquare gets E[a^2] there.
  double CompositeFraction(int level, const dvec3& q, double t, double* meanSquare = nullptr) const
  {
    const glm::vec4 m(this->Levels[level].Sample(q));
    if (meanSquare)
    {
      *meanSquare = vtkVarianceOcclusionGLSL::vo_opacityMapMeanSquare(
        glm::vec2(m), static_cast<float>(this->Shift), static_cast<float>(this->Scale));
    }
    if (this->OpacityModel)
    {
      return vtkVarianceOcclusionGLSL::vo_opacityMapFraction(
        m.x, static_cast<float>(this->Shift), static_cast<float>(this->Scale));
    }
    const bool half = this->Levels[level].Float16 != nullptr;
    return this->Estimator == vtkVarianceOcclusionParameters::EstimatorChebyshev
      ? vtkVarianceOcclusionGLSL::vo_chebyshevBound(glm::vec2(m), static_cast<float>(t),
          static_cast<float>(this->MinimumVariance),
          half ? VO_VARIANCE_NOISE_FLOAT16 : VO_VARIANCE_NOISE_FLOAT32)
      : vtkVarianceOcclusionGLSL::vo_fourMomentEstimate(m, static_cast<float>(t),
          half ? VO_MOMENT_BIAS_FLOAT16 : VO_MOMENT_BIAS_FLOAT32,
          static_cast<float>(this->UpperWeight));
  }

  /**
   * The shader's composition of the levels into occlusion
   * (vtkVarianceOcclusionAmbient.glsl), by its own functions: with cones,
   * each level's fraction(level, q, &meanSquare) where the cone is its
   * width, less the tangent plane planeOffset under p filled with fill, over
   * the stretch of the cone it stands for where the opacity model applies,
   * front to back along each cone, the cones weighted; else the levels at
   * p moved along direction, combined.
   */
  template <typename Fraction>
  double ComposeOcclusion(const dvec3& p, const dvec3& n, const dvec3& direction,
    double planeOffset, double fill, bool opacityModel, const Fraction& fraction) const
  {
    const int levels = static_cast<int>(this->Levels.size());
    if (this->Sampling == vtkVarianceOcclusionParameters::SamplingCones)
    {
      double occlusion = 0.0;
      for (int k = 0; k < this->Cones; ++k)
      {
        const dvec3 axis(vtkVarianceOcclusionGLSL::vo_coneAxis(glm::vec3(n), k, this->Cones));
        float cone = 0.0f;
        for (int level = 0; level < levels; ++level)
        {
          const float sigma = static_cast<float>(this->Levels[level].Sigma);
          const double s = vtkVarianceOcclusionGLSL::vo_coneDistance(this->Cones, sigma);
          const float height = static_cast<float>(s * glm::dot(axis, n) + planeOffset);
          double meanSquare = 0.0;
          float f = vtkVarianceOcclusionGLSL::vo_beyondFilledTangentPlane(
            static_cast<float>(fraction(level, p + axis * s, &meanSquare)), height, sigma,
            static_cast<float>(fill));
          if (opacityModel)
          {
            f = vtkVarianceOcclusionGLSL::vo_opacityPathOcclusion(f, static_cast<float>(meanSquare),
              static_cast<float>(level == 0 ? s : 0.5 * s), static_cast<float>(this->UnitDistance));
          }
          cone = vtkVarianceOcclusionGLSL::vo_accumulateCone(cone, f);
        }
        occlusion += vtkVarianceOcclusionGLSL::vo_coneWeight(k, this->Cones) * cone;
      }
      return occlusion;
    }
    const bool maximum = this->Combine == vtkVarianceOcclusionParameters::CombineMaximum;
    float combined = 0.0f;
    for (int level = 0; level < levels; ++level)
    {
      const double offset = this->OffsetScale * this->Levels[level].Sigma;
      double meanSquare = 0.0;
      float o = static_cast<float>(fraction(level, p + direction * offset, &meanSquare));
      if (opacityModel)
      {
        o = vtkVarianceOcclusionGLSL::vo_opacityPathOcclusion(o, static_cast<float>(meanSquare),
          static_cast<float>(offset), static_cast<float>(this->UnitDistance));
      }
      combined = vtkVarianceOcclusionGLSL::vo_combineLevels(combined, o, maximum);
    }
    return vtkVarianceOcclusionGLSL::vo_combinedOcclusion(combined, levels, maximum);
  }

  /// The shader's vo_occlusion(p, n, toEye, t) of a composite sample, the
  /// cones' tangent plane filled with fill. The composite sample's tangent
  /// plane passes through it, whatever the isosurface threshold mode (the
  /// shader's planeOffset 0).
  double CompositeMapOcclusion(
    const dvec3& p, const dvec3& n, const dvec3& toEye, double t, double fill) const
  {
    const dvec3 direction = this->ViewDependent ? glm::normalize(n + toEye) : n;
    return this->ComposeOcclusion(p, n, direction, 0.0, fill, this->OpacityModel,
      [&](int level, const dvec3& q, double* meanSquare)
      { return this->CompositeFraction(level, q, t, meanSquare); });
  }

  /// The opacity accumulated along p + s d, s in [0, reach], through the
  /// opacity field: K segments sampled at their midpoints, each weighted by
  /// the falloff model.
  double AccumulatedOpacity(const dvec3& p, const dvec3& d, double reach, bool falloff) const
  {
    const Field& field = *this->Occluder;
    const int segments = std::max(1, static_cast<int>(std::lround(reach / this->Step)));
    const double length = reach / segments;
    double transmittance = 1.0, accumulated = 0.0;
    for (int k = 0; k < segments && transmittance >= 1e-4; ++k)
    {
      const double s = (k + 0.5) * length;
      const dvec3 q = p + s * d;
      if (!field.Inside(q))
      {
        break; // outside is empty, and the volume is convex
      }
      const double alpha = this->RayAlpha(field.Sample(q));
      accumulated +=
        transmittance * alpha * (falloff ? glm::clamp(1.0 - s / reach, 0.0, 1.0) : 1.0);
      transmittance *= 1.0 - alpha;
    }
    return accumulated;
  }

  double CompositeRayTraced(const dvec3& p, const dvec3& n, std::uint64_t stream) const
  {
    Random random(this->Seed * 0x100000001b3ULL + stream * 0x9e3779b97f4a7c15ULL + 7);
    random.Next();
    dvec3 tangent, bitangent;
    Basis(n, tangent, bitangent);
    const bool falloff = this->Model == vtkVarianceOcclusionReferenceRenderer::LinearFalloff;
    double occluded = 0.0;
    for (int r = 0; r < this->Rays; ++r)
    {
      // Cosine-weighted, stratified in u1 = sin^2 of the polar angle.
      const double u1 = (r + random.Uniform()) / this->Rays, u2 = random.Uniform();
      const double radius = std::sqrt(u1), phi = 2.0 * glm::pi<double>() * u2;
      const double z = std::sqrt(std::max(0.0, 1.0 - u1));
      const dvec3 d = glm::normalize(
        radius * std::cos(phi) * tangent + radius * std::sin(phi) * bitangent + z * n);
      occluded += this->AccumulatedOpacity(p, d, this->MaximumDistance, falloff);
    }
    return occluded / this->Rays;
  }

  /// The transmittance toward the light from origin, stepped by Step:
  /// along the one ray to its centre (hard shadows), or, for soft shadows,
  /// the mean over Rays rays to points spread uniformly over the light's
  /// disc, seen from origin as a cone of angular diameter LightSize (the
  /// penumbra of width LightSize times the distance that the map's soft
  /// shadows model).
  double CompositeTransmittance(const dvec3& origin, std::uint64_t stream) const
  {
    dvec3 toLight;
    double reach;
    if (!this->TowardLight(origin, toLight, reach))
    {
      return 1.0;
    }
    if (!this->SoftShadows || !(this->LightSize > 0.0))
    {
      return this->TransmittanceAlong(origin, toLight, reach);
    }
    Random random(this->Seed * 0x100000001b3ULL + stream * 0x9e3779b97f4a7c15ULL + 11);
    random.Next();
    dvec3 tangent, bitangent;
    Basis(toLight, tangent, bitangent);
    const double cosineMax = std::cos(std::atan(0.5 * this->LightSize));
    double sum = 0.0;
    for (int r = 0; r < this->Rays; ++r)
    {
      // Uniform over the cap's solid angle, stratified in its cosine.
      const double z = 1.0 - (r + random.Uniform()) / this->Rays * (1.0 - cosineMax);
      const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = 2.0 * glm::pi<double>() * random.Uniform();
      const dvec3 d = glm::normalize(
        radius * std::cos(phi) * tangent + radius * std::sin(phi) * bitangent + z * toLight);
      sum += this->TransmittanceAlong(origin, d, reach);
    }
    return sum / this->Rays;
  }

  double TransmittanceAlong(const dvec3& origin, const dvec3& toLight, double reach) const
  {
    double t0 = 0.0;
    double t1 = std::min(reach, 1e300);
    const Field& field = *this->Occluder;
    if (!field.Inside(origin) || !field.Clip(origin, toLight, t0, t1))
    {
      return 1.0;
    }
    double transmittance = 1.0;
    for (int k = 1; k * this->Step <= t1 && transmittance >= 1e-4; ++k)
    {
      transmittance *= 1.0 - this->ShadowAlpha(field.Sample(origin + k * this->Step * toLight));
    }
    return transmittance;
  }

  /// The view ray through pixel (i, j)'s centre, from the near to the far
  /// plane, clipped to the volume and the clipping planes: its entry point,
  /// direction and the range [t0, t1] from the near plane; false where the
  /// ray misses.
  bool ViewRay(int i, int j, dvec3& entry, dvec3& d, double& t0, double& t1) const
  {
    const double x = 2.0 * (i + 0.5) / this->Width - 1.0;
    const double y = 2.0 * (j + 0.5) / this->Height - 1.0;
    const dvec3 nearPoint = this->Unproject(x, y, -1.0);
    const dvec3 farPoint = this->Unproject(x, y, 1.0);
    d = farPoint - nearPoint;
    const double length = glm::length(d);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      return false;
    }
    d /= length;
    t0 = 0.0;
    t1 = length;
    if (!this->Volume->Clip(nearPoint, d, t0, t1) || !this->ClipToPlanes(nearPoint, d, t0, t1))
    {
      return false;
    }
    entry = nearPoint + t0 * d;
    return true;
  }

  /// The first point from p along n, by steps of Step, whose value is no
  /// longer in the material (inMaterial(value) false), within the occlusion
  /// rays' reach, the volume and what the cuts keep.
  template <typename InMaterial>
  dvec3 OutOf(const dvec3& p, const dvec3& n, InMaterial inMaterial) const
  {
    dvec3 q = p;
    for (int k = 1; k * this->Step <= this->MaximumDistance; ++k)
    {
      if (!inMaterial(this->Volume->Sample(q)))
      {
        break;
      }
      const dvec3 next = p + (k * this->Step) * n;
      if (!this->Volume->Inside(next) || !this->Visible(next))
      {
        break;
      }
      q = next;
    }
    return q;
  }

  /// Out of what the view ray sees: where the opacity function is at most
  /// 0.01, then one voxel further.
  dvec3 OutOfMaterial(const dvec3& p, const dvec3& n) const
  {
    return this->OneVoxelOut(
      this->OutOf(p, n, [this](double s) { return this->Opacity.Evaluate(s) > 0.01; }), n);
  }

  /// The class of a value for layer entry: 0 where the shader's opacity
  /// table is 0, whatever the value; else 2 at or above CompositeThreshold,
  /// 1 under it.
  int ValueClass(double s) const
  {
    return this->TableLookup(this->TableAlpha, 1, 0, s) > 0.0
      ? (s >= this->CompositeThreshold ? 2 : 1)
      : 0;
  }

  /// Out of a layer of the given class (where the view ray sees anything),
  /// then one voxel further.
  dvec3 OutOfLayer(const dvec3& p, const dvec3& n, int layerClass) const
  {
    return this->OneVoxelOut(
      this->OutOf(p, n,
        [this, layerClass](double s)
        { return this->ValueClass(s) == layerClass && this->Opacity.Evaluate(s) > 0.01; }),
      n);
  }

  /// What a composite sample's occlusion and shadows are: the map's
  /// occlusion, the ray-traced one and the transmittance toward the light
  /// (with the sample's shadow weight).
  struct SampleEffects
  {
    double MapOcclusion = 0.0;
    double RayTracedOcclusion = 0.0;
    double Transmittance = 1.0;
    double ShadowWeight = 1.0;
  };

  /// The outward normal of the neighbourhood at q, as the shader's
  /// vo_neighbourhoodNormal: away from the gradient of level 0's mean,
  /// central differences one level-0 voxel each way; fallback where it has
  /// none.
  dvec3 NeighbourhoodNormal(const dvec3& q, const dvec3& fallback) const
  {
    if (this->Levels.empty())
    {
      return fallback;
    }
    const MapLevel& level = this->Levels[0];
    dvec3 difference;
    for (int a = 0; a < 3; ++a)
    {
      dvec3 step(0.0);
      step[a] = level.Spacing[a];
      difference[a] = level.Sample(q + step).x - level.Sample(q - step).x;
    }
    return glm::length(difference) > vtkVarianceOcclusionGLSL::vo_flatNeighbourhood()
      ? -glm::normalize(difference / (2.0 * level.Spacing))
      : fallback;
  }

  /// The effects of a composite sample at p of value s: the map's as the
  /// shader's vo_compositeEffects, oriented by the neighbourhood's normal;
  /// the rays from p, or, for the first sample of a layer of class
  /// layerClass (0: none), from out of the layer.
  SampleEffects CompositeEffects(const dvec3& p, const dvec3& n, const dvec3& toEye, double s,
    double tableAlpha, int layerClass, std::uint64_t stream) const
  {
    SampleEffects effects;
    const bool atLayerEntry = layerClass > 0;
    const double thresholdValue =
      this->CompositeThresholdMode == vtkVarianceOcclusionParameters::CompositeThresholdSampleValue
      ? s
      : this->CompositeThreshold;
    // A layer's entry is estimated half of level 0's sigma out of it.
    const dvec3 estimated =
      atLayerEntry && !this->Levels.empty() ? p + (0.5 * this->Levels[0].Sigma) * n : p;
    if (this->OpacityModel || std::isfinite(thresholdValue))
    {
      const double o =
        this->CompositeMapOcclusion(estimated, this->NeighbourhoodNormal(estimated, n), toEye,
          (thresholdValue - this->Shift) * this->Scale, this->OpacityModel ? tableAlpha : 1.0);
      effects.MapOcclusion = std::isfinite(o) ? glm::clamp(o, 0.0, 1.0) : 0.0;
    }

    const dvec3 origin =
      atLayerEntry && (this->DoRays || this->DoShadow) ? this->OutOfLayer(p, n, layerClass) : p;
    if (this->DoRays)
    {
      effects.RayTracedOcclusion =
        glm::clamp(this->CompositeRayTraced(origin, n, stream), 0.0, 1.0);
    }
    if (this->DoShadow)
    {
      effects.Transmittance = glm::clamp(
        this->CompositeTransmittance(atLayerEntry ? origin : this->OneVoxelOut(p, n), stream), 0.0,
        1.0);
      effects.ShadowWeight = this->OpacityWeightedShadows ? tableAlpha : 1.0;
    }
    return effects;
  }

  void CompositePixel(int i, int j)
  {
    const vtkIdType pixel = static_cast<vtkIdType>(j) * this->Width + i;
    this->HitMask[pixel] = this->Alpha[pixel] = this->MapOnly[pixel] = this->RaysOnly[pixel] =
      this->ShadowOnly[pixel] = this->SurfaceVisibility[pixel] =
        this->SurfaceShadowVisibility[pixel] = 0.0f;
    for (int c = 0; c < 3; ++c)
    {
      this->Color[3 * pixel + c] = this->ColorUnoccluded[3 * pixel + c] = 0.0f;
    }
    dvec3 entry, d;
    double t0, t1;
    if (!this->ViewRay(i, j, entry, d, t0, t1))
    {
      return;
    }
    double alpha = 0.0, mapOnly = 0.0, raysOnly = 0.0, shadowOnly = 0.0;
    dvec3 color(0.0), unoccluded(0.0);
    // The visible surface: where the composited alpha reaches one half.
    bool surface = false;
    dvec3 surfaceOrigin(0.0), surfaceNormal(0.0);
    const double threshold = 1.0 - 1.0 / 255.0;
    int layerClass = 0;
    SampleEffects layer;
    // As VTK, the first sample lies one step past the entry.
    for (int k = 1; t0 + k * this->Step <= t1 && alpha <= threshold; ++k)
    {
      const dvec3 p = entry + (k * this->Step) * d;
      if (this->Cropped(p))
      {
        continue;
      }
      const double s = this->Volume->Sample(p);
      const double a = this->Opacity.Evaluate(s);
      if (!(a > 0.0))
      {
        continue;
      }
      const double sampleAlpha =
        a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, this->Step / this->UnitDistance);
      const double weight = (1.0 - alpha) * sampleAlpha;
      const dvec3 toEye =
        this->Parallel ? -this->ViewDirection : glm::normalize(this->CameraPosition - p);
      const dvec3 gradient = this->Volume->Gradient(p);
      const dvec3 n = glm::length(gradient) > 1e-12 ? -glm::normalize(gradient) : toEye;
      const double tableAlpha = this->TableLookup(this->TableAlpha, 1, 0, s);

      // The layer the sample is in, as the shader's vo_compositeShade: a run
      // of samples of one class, which goes on while the point a step back
      // is of the same class and not cut away, and takes its first sample's
      // effects. The truth of those starts out of the layer.
      const int sampleClass = this->ValueClass(s);
      const dvec3 previous = p - this->Step * d;
      const bool continued = this->LayerEntry && sampleClass != 0 && sampleClass == layerClass &&
        this->ValueClass(this->Volume->Sample(previous)) == sampleClass && this->Visible(previous);
      layerClass = sampleClass;
      if (!continued)
      {
        const std::uint64_t stream = static_cast<std::uint64_t>(pixel) * 0x10000ULL + k;
        layer = this->CompositeEffects(
          p, n, toEye, s, tableAlpha, this->LayerEntry ? sampleClass : 0, stream);
      }
      const double o = layer.MapOcclusion;
      mapOnly += weight * (1.0 - o);
      if (this->DoRays)
      {
        raysOnly += weight * (1.0 - layer.RayTracedOcclusion);
      }
      if (this->DoShadow)
      {
        shadowOnly += weight *
          glm::clamp(1.0 - this->ShadowStrength * layer.ShadowWeight * (1.0 - layer.Transmittance),
            0.0, 1.0);
      }

      // VTK's lighting, split (a headlight: toward the eye).
      const dvec3 c(this->TableLookup(this->TableColor, 3, 0, s),
        this->TableLookup(this->TableColor, 3, 1, s), this->TableLookup(this->TableColor, 3, 2, s));
      const double ambientLight = 1.0 - this->OcclusionStrength * o;
      dvec3 lit, litUnoccluded;
      if (this->Shade)
      {
        const double nDotL = std::abs(glm::dot(n, toEye));
        const dvec3 ambient = this->Ambient * c;
        const dvec3 diffuse = this->Diffuse * nDotL * c;
        const dvec3 specular(this->Specular * std::pow(nDotL, this->SpecularPower));
        lit = glm::clamp(ambientLight * (ambient + diffuse) + specular, 0.0, 1.0);
        litUnoccluded = glm::clamp(ambient + diffuse + specular, 0.0, 1.0);
      }
      else
      {
        lit = ambientLight * c;
        litUnoccluded = c;
      }
      color += weight * lit;
      unoccluded += weight * litUnoccluded;
      alpha += weight;
      if (!surface && alpha >= 0.5)
      {
        surface = true;
        surfaceOrigin = this->OutOfMaterial(p, n);
        surfaceNormal = n;
      }
    }
    if (surface)
    {
      const std::uint64_t stream = static_cast<std::uint64_t>(pixel) * 0x10000ULL + 0xffffULL;
      this->SurfaceVisibility[pixel] = static_cast<float>(
        1.0 - glm::clamp(this->CompositeRayTraced(surfaceOrigin, surfaceNormal, stream), 0.0, 1.0));
      this->SurfaceShadowVisibility[pixel] = static_cast<float>(
        glm::clamp(this->CompositeTransmittance(surfaceOrigin, stream), 0.0, 1.0));
    }
    auto finite = [](double value)
    { return std::isfinite(value) ? static_cast<float>(value) : 0.0f; };
    this->HitMask[pixel] = alpha > 0.0 ? 1.0f : 0.0f;
    this->Alpha[pixel] = finite(alpha);
    this->MapOnly[pixel] = finite(mapOnly);
    this->RaysOnly[pixel] = finite(raysOnly);
    this->ShadowOnly[pixel] = finite(shadowOnly);
    for (int c = 0; c < 3; ++c)
    {
      this->Color[3 * pixel + c] = finite(color[c]);
      this->ColorUnoccluded[3 * pixel + c] = finite(unoccluded[c]);
    }
  }

  void Pixel(int i, int j)
  {
    const vtkIdType pixel = static_cast<vtkIdType>(j) * this->Width + i;
    this->HitMask[pixel] = 0.0f;
    for (int c = 0; c < 3; ++c)
    {
      this->HitPosition[3 * pixel + c] = 0.0f;
      this->Normal[3 * pixel + c] = 0.0f;
    }
    this->MapOcclusion[pixel] = this->RayTraced[pixel] = this->Neighbourhood[pixel] =
      this->Shadow[pixel] = 0.0f;

    dvec3 entry, d;
    double t0, t1;
    if (!this->ViewRay(i, j, entry, d, t0, t1))
    {
      return;
    }
    // VTK's rule, and the mapper's: the first crossing of the isovalue
    // between two samples, in either direction. A ray that enters the volume
    // inside the surface is shaded where it first leaves it. Cropped samples
    // leave the state as it was (it starts outside if the first is cropped),
    // and a crossing just after them is not refined.
    // As VTK, a sample equal to the isovalue crosses nothing: the state
    // turns inside above it and outside below it. As VTK, the first sample
    // lies one step past the entry, not on it: where a noisy scan crosses
    // the isovalue within that step, a ray sampled from the entry finds a
    // crossing VTK's does not (5% of the foot's rays at 40).
    auto inside = [&](const dvec3& q) { return this->Volume->Sample(q) >= this->Isovalue; };
    auto crosses = [&](const dvec3& q, bool from)
    {
      const double v = this->Volume->Sample(q);
      return from ? v < this->Isovalue : v > this->Isovalue;
    };
    if (t0 + this->Step > t1)
    {
      return;
    }
    const dvec3 first = entry + this->Step * d;
    bool state = !this->Cropped(first) && inside(first);
    bool previousSampled = !this->Cropped(first);
    bool found = false;
    dvec3 p;
    for (int k = 2;; ++k)
    {
      const double t = k * this->Step;
      if (t0 + t > t1)
      {
        break;
      }
      const dvec3 q = entry + t * d;
      if (this->Cropped(q))
      {
        previousSampled = false;
        continue;
      }
      if (crosses(q, state))
      {
        // With no refinement steps, the sample after the crossing (VTK's).
        p = previousSampled && this->Refinements > 0
          ? entry + this->Refine(*this->Volume, entry, d, t - this->Step, t, state) * d
          : q;
        found = true;
        break;
      }
      previousSampled = true;
    }
    if (!found)
    {
      return;
    }

    // The normal faces the lower values, where the empty space is.
    const dvec3 toEye =
      this->Parallel ? -this->ViewDirection : glm::normalize(this->CameraPosition - p);
    const dvec3 gradient = this->Volume->Gradient(p);
    const dvec3 n = glm::length(gradient) > 1e-12 ? -glm::normalize(gradient) : -d;

    // The map's occlusion, as the mapper's shader computes it.
    double tData;
    if (this->ThresholdMode == vtkVarianceOcclusionParameters::ThresholdHalfVoxelBelow)
    {
      tData = this->Volume->Sample(p - n * this->HalfVoxelAlong(n));
    }
    else if (this->ThresholdMode == vtkVarianceOcclusionParameters::ThresholdIsovalue)
    {
      tData = this->Isovalue;
    }
    else
    {
      tData = this->FixedThreshold;
    }
    const double t = (tData - this->Shift) * this->Scale;
    // The estimate from the map, by the shader's own functions (float, as
    // on the GPU), and the exact fraction it estimates.
    auto mapFraction = [&](int level, const dvec3& q)
    {
      const glm::vec4 m(this->Levels[level].Sample(q));
      const bool half = this->Levels[level].Float16 != nullptr;
      return static_cast<double>(
        this->Estimator == vtkVarianceOcclusionParameters::EstimatorChebyshev
          ? vtkVarianceOcclusionGLSL::vo_chebyshevBound(glm::vec2(m), static_cast<float>(t),
              static_cast<float>(this->MinimumVariance),
              half ? VO_VARIANCE_NOISE_FLOAT16 : VO_VARIANCE_NOISE_FLOAT32)
          : vtkVarianceOcclusionGLSL::vo_fourMomentEstimate(m, static_cast<float>(t),
              half ? VO_MOMENT_BIAS_FLOAT16 : VO_MOMENT_BIAS_FLOAT32,
              static_cast<float>(this->UpperWeight)));
    };
    auto exactFraction = [&](int level, const dvec3& q)
    { return this->DoNeighbourhood ? this->NeighbourhoodLevel(level, q, tData) : 0.0; };
    // How far under p the occluding voxels of a flat surface end, as the
    // shader takes it (vo_occlusion).
    const double planeOffset =
      this->ThresholdMode == vtkVarianceOcclusionParameters::ThresholdIsovalue
      ? -this->HalfVoxelAlong(n)
      : 0.0;
    const dvec3 direction = this->ViewDependent ? glm::normalize(n + toEye) : n;
    const double mapCombined = this->ComposeOcclusion(p, n, direction, planeOffset, 1.0, false,
      [&](int level, const dvec3& q, double*) { return mapFraction(level, q); });
    const double exactCombined = this->ComposeOcclusion(p, n, direction, planeOffset, 1.0, false,
      [&](int level, const dvec3& q, double*) { return exactFraction(level, q); });

    this->HitMask[pixel] = 1.0f;
    for (int c = 0; c < 3; ++c)
    {
      this->HitPosition[3 * pixel + c] = static_cast<float>(p[c]);
      this->Normal[3 * pixel + c] = static_cast<float>(n[c]);
    }
    auto finite = [](double value)
    { return std::isfinite(value) ? static_cast<float>(value) : 0.0f; };
    this->MapOcclusion[pixel] = finite(glm::clamp(mapCombined, 0.0, 1.0));
    this->Neighbourhood[pixel] = finite(exactCombined);
    if (this->DoRays)
    {
      this->RayTraced[pixel] = finite(this->RayTracedOcclusion(p, n, pixel));
    }
    if (this->DoShadow)
    {
      this->Shadow[pixel] = finite(this->ShadowVisibility(p, n));
    }
  }
};

vtkSmartPointer<vtkFloatArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  array->FillValue(0.0f);
  return array;
}
} // namespace

//------------------------------------------------------------------------------
vtkVarianceOcclusionReferenceRenderer::vtkVarianceOcclusionReferenceRenderer()
  : Parameters(vtkSmartPointer<vtkVarianceOcclusionParameters>::New())
{
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionReferenceRenderer::SetOcclusionParameters(
  vtkVarianceOcclusionParameters* parameters)
{
  if (parameters && parameters != this->Parameters)
  {
    this->Parameters = parameters;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionReferenceRenderer::~vtkVarianceOcclusionReferenceRenderer()
{
  this->SetCamera(nullptr);
  this->SetOcclusionMap(nullptr);
  this->SetClippingPlanes(nullptr);
  this->SetVolumeProperty(nullptr);
  this->SetOpacityMap(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionReferenceRenderer::GetBlendModeAsString()
{
  return this->BlendMode == CompositeBlend ? "Composite" : "Isosurface";
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionReferenceRenderer::EvaluateOpacity(
  vtkPiecewiseFunction* function, double s)
{
  if (!function)
  {
    return 0.0;
  }
  OpacityCurve curve;
  curve.Copy(function);
  return curve.Evaluate(s);
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap* vtkVarianceOcclusionReferenceRenderer::GetEffectiveOcclusionMap()
{
  return this->LastMap;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkVarianceOcclusionReferenceRenderer::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Camera)
  {
    time = std::max(time, this->Camera->GetMTime());
  }
  if (this->OcclusionMap)
  {
    time = std::max(time, this->OcclusionMap->GetMTime());
  }
  time = std::max(time, this->Parameters->GetMTime());
  if (this->OpacityMap)
  {
    time = std::max(time, this->OpacityMap->GetMTime());
  }
  if (this->VolumeProperty && this->BlendMode == CompositeBlend)
  {
    // The property's MTime holds its transfer functions'; their getters
    // would create defaults (an RGB function turns a grey property RGB).
    time = std::max(time, this->VolumeProperty->GetMTime());
  }
  if (this->ClippingPlanes)
  {
    time = std::max(time, this->ClippingPlanes->GetMTime());
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      time = std::max(time, plane->GetMTime());
    }
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(0, this->ImageSize[0]) - 1, 0,
    std::max(0, this->ImageSize[1]) - 1, 0, 0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionReferenceRenderer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastMap = nullptr;
  this->LastNumberOfOcclusionLevels = 0;
  if (!input)
  {
    vtkErrorMacro("No input volume: connect a vtkImageData to port 0.");
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The input volume has no point scalars.");
    return 0;
  }
  if (!this->Camera)
  {
    vtkErrorMacro("No camera: call SetCamera() before updating.");
    return 0;
  }
  const bool composite = this->BlendMode == CompositeBlend;
  const bool opacityModel = composite &&
    this->Parameters->GetCompositeOcclusionModel() ==
      vtkVarianceOcclusionParameters::CompositeOpacityMap;
  if (composite && !this->VolumeProperty)
  {
    vtkErrorMacro("The composite blend mode needs a volume property: call SetVolumeProperty() "
                  "with the scalar opacity and color functions.");
    return 0;
  }
  if (composite && !(this->VolumeProperty->GetScalarOpacityUnitDistance(0) > 0.0))
  {
    vtkErrorMacro("The volume property's scalar opacity unit distance must be positive, got "
      << this->VolumeProperty->GetScalarOpacityUnitDistance(0) << ".");
    return 0;
  }
  if (this->ImageSize[0] <= 0 || this->ImageSize[1] <= 0)
  {
    vtkErrorMacro("The image size " << this->ImageSize[0] << " x " << this->ImageSize[1]
                                    << " is empty: set ImageSize to at least 1 x 1.");
    return 0;
  }
  if (!input->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro("The input's direction matrix is not the identity; only axis-aligned "
                  "volumes are supported.");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2] != scalars->GetNumberOfTuples() ||
    dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorMacro("The input's scalars do not match its " << dims[0] << " x " << dims[1] << " x "
                                                          << dims[2] << " extent.");
    return 0;
  }

  // The field: component 0 as float; non-finite values as the map treats them.
  Field field;
  std::copy(dims, dims + 3, field.Dims);
  {
    double spacing[3];
    input->GetSpacing(spacing);
    int extent[6];
    input->GetExtent(extent);
    double lower[3];
    const double start[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    input->TransformContinuousIndexToPhysicalPoint(start, lower);
    for (int a = 0; a < 3; ++a)
    {
      if (!(spacing[a] > 0.0))
      {
        vtkErrorMacro(
          "The input's spacing must be positive, got " << spacing[a] << " on axis " << a << ".");
        return 0;
      }
      field.Spacing[a] = spacing[a];
      field.Origin[a] = lower[a];
      field.Lower[a] = lower[a];
      field.Upper[a] = lower[a] + (dims[a] - 1) * spacing[a];
    }
  }
  double range[2];
  scalars->GetFiniteRange(range, 0);
  if (!(range[0] <= range[1]))
  {
    vtkErrorMacro("The input's scalars have no finite value.");
    return 0;
  }
  const vtkIdType voxels = scalars->GetNumberOfTuples();
  field.Values.resize(static_cast<size_t>(voxels));
  vtkIdType nonFinite = 0;
  const vtkSmartPointer<vtkDataArray> finite =
    vtkVarianceOcclusionMapInputs::NewFiniteCopy(scalars, nonFinite);
  vtkDataArray* finiteScalars = finite ? finite.GetPointer() : scalars;
  auto copyField = [&](auto* array)
  {
    const auto values = vtk::DataArrayTupleRange(array);
    vtkSMPTools::For(0, voxels,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType v = begin; v < end; ++v)
        {
          field.Values[v] = static_cast<float>(values[v][0]);
        }
      });
  };
  if (!vtkArrayDispatch::Dispatch::Execute(finiteScalars, copyField))
  {
    // Any other array type, through the generic API (not thread-safe).
    for (vtkIdType v = 0; v < voxels; ++v)
    {
      field.Values[v] = static_cast<float>(finiteScalars->GetComponent(v, 0));
    }
  }
  // The field as an array (not a copy), for the map's inputs.
  vtkNew<vtkFloatArray> fieldArray;
  fieldArray->SetArray(field.Values.data(), voxels, 1);
  this->UpdateProgress(0.02);

  // What is cut away, and the field that occludes: with the cut-away space
  // at the lowest value unless it is to keep occluding.
  Renderer renderer;
  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      const double* n = plane->GetNormal();
      const double* o = plane->GetOrigin();
      renderer.Planes.emplace_back(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
    }
  }
  renderer.Cropping = this->Cropping;
  std::copy(this->CroppingRegionPlanes, this->CroppingRegionPlanes + 6, renderer.Crop);
  renderer.CropFlags = this->CroppingRegionFlags;
  const bool cut =
    !this->Parameters->GetCutAwayMaterialOccludes() && (this->Cropping || !renderer.Planes.empty());
  const auto visibleVoxel = [&](int i, int j, int k)
  { return renderer.Visible(field.Origin + dvec3(i, j, k) * field.Spacing); };
  Field visible;
  vtkNew<vtkImageData> visibleImage;
  if (cut)
  {
    visible = field;
    vtkNew<vtkFloatArray> values;
    values->SetName("VisibleScalars");
    values->SetNumberOfTuples(voxels);
    vtkVarianceOcclusionMapInputs::CopyVisibleComponent(
      input, fieldArray, 0, range[0], visibleVoxel, values);
    std::copy(values->GetPointer(0), values->GetPointer(0) + voxels, visible.Values.begin());
    visibleImage->SetDimensions(dims);
    visibleImage->SetOrigin(field.Origin.x, field.Origin.y, field.Origin.z);
    visibleImage->SetSpacing(field.Spacing.x, field.Spacing.y, field.Spacing.z);
    visibleImage->GetPointData()->SetScalars(values);
  }

  // The map: the user's, or one built from the input (its visible part);
  // for the composite blend mode's opacity model, the opacity map.
  vtkVarianceOcclusionMap* map = opacityModel ? this->OpacityMap : this->OcclusionMap;
  vtkPiecewiseFunction* opacityFunction =
    composite ? this->VolumeProperty->GetScalarOpacity(0) : nullptr;
  if (opacityModel && map && !(map->GetScalarShift() == 0.0 && map->GetScalarScale() == 1.0))
  {
    double normalization[2];
    map->GetNormalizationRange(normalization);
    if (!(normalization[0] == 0.0 && normalization[1] == 1.0))
    {
      vtkErrorMacro("CompositeOpacityMap needs a map of opacities normalised over [0, 1] (e.g. "
                    "the mapper's GetOpacityMap()); the OpacityMap given is normalised over ["
        << normalization[0] << ", " << normalization[1] << "].");
      return 0;
    }
  }
  if (opacityModel && !map)
  {
    // As vtkVarianceOcclusionVolumeMapper::UpdateOpacityMap: a table of the
    // opacity function over the finite range, per voxel, cut-away space 0.
    if (!this->InternalOpacityMap)
    {
      this->InternalOpacityMap = vtkSmartPointer<vtkVarianceOcclusionMap>::New();
      this->InternalOpacityMap->SetNormalizationRange(0.0, 1.0);
      this->InternalOpacityMap->SetNumberOfMoments(2);
      this->InternalOpacityMapTime = 0;
    }
    const vtkMTimeType sourceTime = std::max({ input->GetMTime(), scalars->GetMTime(),
      opacityFunction->GetMTime(), this->Parameters->GetMTime() });
    if (cut || sourceTime > this->InternalOpacityMapTime ||
      this->InternalOpacityMap->GetNumberOfBuiltLevels() == 0)
    {
      vtkNew<vtkFloatArray> opacities;
      opacities->SetName("Opacity");
      opacities->SetNumberOfTuples(voxels);
      vtkVarianceOcclusionMapInputs::FillOpacity(input, fieldArray, 0,
        vtkVarianceOcclusionMapInputs::OpacityTable(opacityFunction, range[0], range[1]), range[0],
        range[1], cut, visibleVoxel, opacities->GetPointer(0));
      vtkNew<vtkImageData> opacityImage;
      opacityImage->CopyStructure(input);
      opacityImage->GetPointData()->SetScalars(opacities);
      this->InternalOpacityMap->SetInputData(opacityImage);
      this->InternalOpacityMap->Modified();
      this->InternalOpacityMapTime = sourceTime;
    }
    this->InternalOpacityMap->SetNumberOfLevels(this->Parameters->GetNumberOfOcclusionLevels());
    map = this->InternalOpacityMap;
  }
  if (!map)
  {
    if (!this->InternalMap)
    {
      this->InternalMap = vtkSmartPointer<vtkVarianceOcclusionMap>::New();
    }
    vtkImageData* mapInput =
      vtkImageData::SafeDownCast(this->InternalMap->GetNumberOfInputConnections(0) > 0
          ? this->InternalMap->GetInputDataObject(0, 0)
          : nullptr);
    if (!mapInput)
    {
      vtkNew<vtkImageData> copy;
      this->InternalMap->SetInputData(copy);
      mapInput = copy;
    }
    if (cut)
    {
      mapInput->ShallowCopy(visibleImage);
    }
    else if (mapInput->GetMTime() < input->GetMTime() ||
      mapInput->GetPointData()->GetScalars() != scalars)
    {
      mapInput->ShallowCopy(input);
    }
    this->InternalMap->SetNumberOfLevels(this->Parameters->GetNumberOfOcclusionLevels());
    this->InternalMap->SetNumberOfMoments(vtkVarianceOcclusionParameters::EstimatorNeedsFourMoments(
                                            this->Parameters->GetOcclusionEstimator())
        ? 4
        : 2);
    map = this->InternalMap;
  }
  if (map->GetNumberOfInputConnections(0) > 0)
  {
    map->Update();
  }
  const int levels =
    std::min(this->Parameters->GetNumberOfOcclusionLevels(), map->GetNumberOfBuiltLevels());
  if (levels < 1)
  {
    vtkErrorMacro("The occlusion map has no levels: it failed to build or was never updated.");
    return 0;
  }

  renderer.Volume = &field;
  renderer.Occluder = &field;
  renderer.Levels.resize(levels);
  for (int level = 0; level < levels; ++level)
  {
    vtkImageData* image = map->GetLevel(level);
    vtkDataArray* moments = image ? image->GetPointData()->GetArray("Moments") : nullptr;
    if (!moments || moments->GetNumberOfComponents() < 2 ||
      (moments->GetDataType() != VTK_FLOAT && moments->GetDataType() != VTK_UNSIGNED_SHORT))
    {
      vtkErrorMacro("Level " << level << " of the occlusion map has no valid \"Moments\" array.");
      return 0;
    }
    MapLevel& target = renderer.Levels[level];
    if (moments->GetDataType() == VTK_FLOAT)
    {
      target.Float32 = static_cast<const float*>(moments->GetVoidPointer(0));
    }
    else
    {
      target.Float16 = static_cast<const unsigned short*>(moments->GetVoidPointer(0));
    }
    target.Components = moments->GetNumberOfComponents();
    image->GetDimensions(target.Dims);
    int extent[6];
    image->GetExtent(extent);
    const double start[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    double origin[3];
    image->TransformContinuousIndexToPhysicalPoint(start, origin);
    target.Origin = dvec3(origin[0], origin[1], origin[2]);
    const double* spacing = image->GetSpacing();
    target.Spacing = dvec3(spacing[0], spacing[1], spacing[2]);
    target.Sigma = map->GetLevelSigma(level);
  }
  renderer.Shift = map->GetScalarShift();
  renderer.Scale = map->GetScalarScale();
  // As the mapper: a map of two moments gets Chebyshev's bound.
  int estimator = this->Parameters->GetOcclusionEstimator();
  if (!opacityModel && vtkVarianceOcclusionParameters::EstimatorNeedsFourMoments(estimator) &&
    renderer.Levels[0].Components < 4)
  {
    vtkErrorMacro("The estimator " << this->Parameters->GetOcclusionEstimatorAsString()
                                   << " needs an occlusion map of four moments; this map has "
                                   << renderer.Levels[0].Components
                                   << ". Using Chebyshev's bound.");
    estimator = vtkVarianceOcclusionParameters::EstimatorChebyshev;
  }

  // The map's filter as 1-D operators, for the exact neighbourhood sums.
  if (this->ComputeNeighbourhoodOcclusion && !composite)
  {
    for (int a = 0; a < 3; ++a)
    {
      renderer.Operators[a] = BuildOperators(map, a, dims[a], levels);
      for (int level = 0; level < levels; ++level)
      {
        if (static_cast<int>(renderer.Operators[a][level].First.size()) !=
          renderer.Levels[level].Dims[a])
        {
          vtkErrorMacro("The occlusion map does not match the input (level "
            << level << " has " << renderer.Levels[level].Dims[a] << " samples along axis " << a
            << ", the input gives " << renderer.Operators[a][level].First.size()
            << "): build it from the same volume.");
          return 0;
        }
      }
    }
    (cut ? visible : field).BuildBricks();
  }
  renderer.Occluder = cut ? &visible : &field;
  this->UpdateProgress(0.05);

  // Parameters, after the automatic choices.
  const double minSpacing = std::min({ field.Spacing.x, field.Spacing.y, field.Spacing.z });
  const double maxSpacing = std::max({ field.Spacing.x, field.Spacing.y, field.Spacing.z });
  this->LastSampleDistance = this->SampleDistance > 0.0 ? this->SampleDistance : 0.5 * minSpacing;
  this->LastMaximumDistance = this->MaximumDistance > 0.0
    ? this->MaximumDistance
    : (this->Parameters->GetOcclusionOffsetScale() + 2.0) * renderer.Levels[levels - 1].Sigma;
  this->LastNumberOfOcclusionLevels = levels;
  this->LastMap = map;

  const int width = this->ImageSize[0], height = this->ImageSize[1];
  renderer.Width = width;
  renderer.Height = height;
  vtkMatrix4x4* projection =
    this->Camera->GetCompositeProjectionTransformMatrix(width / static_cast<double>(height), -1, 1);
  vtkMatrix4x4::Invert(projection->GetData(), renderer.InverseMatrix);
  const double* position = this->Camera->GetPosition();
  renderer.CameraPosition = dvec3(position[0], position[1], position[2]);
  const double* projectionDirection = this->Camera->GetDirectionOfProjection();
  renderer.ViewDirection =
    dvec3(projectionDirection[0], projectionDirection[1], projectionDirection[2]);
  renderer.Parallel = this->Camera->GetParallelProjection() != 0;
  renderer.Isovalue = this->Isovalue;
  renderer.Step = this->LastSampleDistance;
  renderer.Refinements = this->Parameters->GetNumberOfRefinementSteps();
  renderer.Rays = this->NumberOfRays;
  renderer.MaximumDistance = this->LastMaximumDistance;
  renderer.Model = this->OcclusionModel;
  const dvec3 light(this->LightDirection[0], this->LightDirection[1], this->LightDirection[2]);
  renderer.LightDirection = glm::length(light) > 0.0 ? glm::normalize(light) : dvec3(0, 0, 1);
  renderer.LightPosition =
    dvec3(this->LightPosition[0], this->LightPosition[1], this->LightPosition[2]);
  renderer.Positional = this->PositionalLight;
  renderer.OffsetScale = this->Parameters->GetOcclusionOffsetScale();
  renderer.Combine = this->Parameters->GetOcclusionCombineMode();
  renderer.ThresholdMode = this->Parameters->GetOcclusionThresholdMode();
  renderer.FixedThreshold = this->Parameters->GetOcclusionThresholdValue();
  renderer.ViewDependent = this->Parameters->GetViewDependentOcclusion();
  renderer.MinimumVariance = this->Parameters->GetMinimumVariance();
  renderer.Estimator = estimator;
  renderer.UpperWeight = vtkVarianceOcclusionParameters::GetUpperBoundWeight(
    estimator, this->Parameters->GetOcclusionEstimatorBlend());
  renderer.Sampling = this->Parameters->GetOcclusionSampling();
  renderer.Cones = this->Parameters->GetNumberOfOcclusionCones();
  renderer.Lift = 0.01 * minSpacing;
  renderer.Seed = this->RandomSeed;
  renderer.DoRays = this->ComputeRayTracedOcclusion;
  renderer.DoNeighbourhood = this->ComputeNeighbourhoodOcclusion && !composite;
  renderer.DoShadow = this->ComputeShadowVisibility;

  // The output image and its arrays.
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkPointData* pointData = output->GetPointData();
  pointData->Initialize();
  const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
  auto add = [&](const char* name, int components)
  {
    vtkSmartPointer<vtkFloatArray> array = NewArray(name, components, pixels);
    pointData->AddArray(array);
    return array->GetPointer(0);
  };
  if (composite)
  {
    vtkVolumeProperty* property = this->VolumeProperty;
    renderer.Composite = true;
    renderer.Opacity.Copy(opacityFunction);
    renderer.UnitDistance = property->GetScalarOpacityUnitDistance(0);
    {
      const double step = this->LastSampleDistance;
      const int segments =
        std::max(1, static_cast<int>(std::lround(this->LastMaximumDistance / step)));
      renderer.RayAlpha.Build(renderer.Opacity, range[0], range[1],
        this->LastMaximumDistance / segments / renderer.UnitDistance);
      renderer.ShadowAlpha.Build(
        renderer.Opacity, range[0], range[1], step / renderer.UnitDistance);
    }
    renderer.OpacityModel = opacityModel;
    renderer.CompositeThresholdMode = this->Parameters->GetCompositeThresholdMode();
    renderer.CompositeThreshold = vtkVarianceOcclusionParameters::FindOpacityThreshold(
      opacityFunction, range[0], range[1], this->Parameters->GetCompositeOpacityLevel());
    renderer.Shade = property->GetShade(0) != 0;
    renderer.Ambient = property->GetAmbient(0);
    renderer.Diffuse = property->GetDiffuse(0);
    renderer.Specular = property->GetSpecular(0);
    renderer.SpecularPower = property->GetSpecularPower(0);
    renderer.OcclusionStrength =
      this->Parameters->GetAmbientOcclusion() ? this->Parameters->GetOcclusionStrength() : 0.0;
    renderer.ShadowStrength = this->Parameters->GetShadowStrength();
    renderer.OpacityWeightedShadows = this->Parameters->GetOpacityWeightedShadows();
    renderer.LayerEntry = this->Parameters->GetCompositeLayerEntryOcclusion();
    renderer.SoftShadows =
      this->Parameters->GetShadowMode() == vtkVarianceOcclusionParameters::ShadowSoft;
    renderer.LightSize = this->Parameters->GetShadowLightSize();
    // The mapper's tables (its ColorTableSize) over the finite range.
    constexpr int tableSize = 1024;
    renderer.TableLow = range[0];
    renderer.TableHigh = range[1];
    std::vector<double> alphas(tableSize), colors(3 * tableSize);
    opacityFunction->GetTable(range[0], range[1], tableSize, alphas.data());
    renderer.TableAlpha.resize(tableSize);
    for (int i = 0; i < tableSize; ++i)
    {
      renderer.TableAlpha[i] = static_cast<float>(std::min(1.0, std::max(0.0, alphas[i])));
    }
    if (property->GetColorChannels(0) == 1)
    {
      property->GetGrayTransferFunction(0)->GetTable(range[0], range[1], tableSize, alphas.data());
      for (int i = 0; i < tableSize; ++i)
      {
        std::fill_n(&colors[3 * i], 3, alphas[i]);
      }
    }
    else
    {
      property->GetRGBTransferFunction(0)->GetTable(range[0], range[1], tableSize, colors.data());
    }
    renderer.TableColor.assign(colors.begin(), colors.end());

    renderer.HitMask = add("HitMask", 1);
    renderer.Alpha = add("CompositeAlpha", 1);
    renderer.MapOnly = add("CompositeMapOcclusionOnly", 1);
    renderer.RaysOnly = add("CompositeRayTracedOcclusionOnly", 1);
    renderer.ShadowOnly = add("CompositeShadowOnly", 1);
    renderer.SurfaceVisibility = add("CompositeSurfaceVisibility", 1);
    renderer.SurfaceShadowVisibility = add("CompositeSurfaceShadowVisibility", 1);
    renderer.Color = add("CompositeColor", 3);
    renderer.ColorUnoccluded = add("CompositeColorUnoccluded", 3);
    pointData->SetActiveScalars("CompositeMapOcclusionOnly");
  }
  else
  {
    renderer.HitMask = add("HitMask", 1);
    renderer.HitPosition = add("HitPosition", 3);
    renderer.Normal = add("Normal", 3);
    renderer.MapOcclusion = add("MapOcclusion", 1);
    renderer.RayTraced = add("RayTracedOcclusion", 1);
    renderer.Neighbourhood = add("NeighbourhoodOcclusion", 1);
    renderer.Shadow = add("ShadowVisibility", 1);
    pointData->SetActiveScalars("MapOcclusion");
  }

  // Row blocks in parallel, progress in between.
  const int batches = std::min(height, 20);
  for (int b = 0; b < batches; ++b)
  {
    const int begin = height * b / batches, end = height * (b + 1) / batches;
    vtkSMPTools::For(begin * static_cast<vtkIdType>(width), end * static_cast<vtkIdType>(width),
      std::max(1, width / 4),
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType pixel = first; pixel < last; ++pixel)
        {
          if (composite)
          {
            renderer.CompositePixel(
              static_cast<int>(pixel % width), static_cast<int>(pixel / width));
          }
          else
          {
            renderer.Pixel(static_cast<int>(pixel % width), static_cast<int>(pixel / width));
          }
        }
      });
    this->UpdateProgress(0.05 + 0.95 * (b + 1) / batches);
    if (this->GetAbortExecute())
    {
      break;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Isovalue: " << this->Isovalue << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "OcclusionModel: "
     << (this->OcclusionModel == AllOrNothing ? "AllOrNothing" : "LinearFalloff") << "\n";
  os << indent << "LightDirection: " << this->LightDirection[0] << " " << this->LightDirection[1]
     << " " << this->LightDirection[2] << "\n";
  os << indent << "LightPosition: " << this->LightPosition[0] << " " << this->LightPosition[1]
     << " " << this->LightPosition[2] << "\n";
  os << indent << "PositionalLight: " << (this->PositionalLight ? "On" : "Off") << "\n";
  os << indent << "OcclusionMap: " << this->OcclusionMap << "\n";
  os << indent << "ClippingPlanes: " << this->ClippingPlanes << "\n";
  os << indent << "Cropping: " << (this->Cropping ? "On" : "Off") << "\n";
  os << indent << "CroppingRegionPlanes: " << this->CroppingRegionPlanes[0] << " "
     << this->CroppingRegionPlanes[1] << " " << this->CroppingRegionPlanes[2] << " "
     << this->CroppingRegionPlanes[3] << " " << this->CroppingRegionPlanes[4] << " "
     << this->CroppingRegionPlanes[5] << "\n";
  os << indent << "CroppingRegionFlags: " << this->CroppingRegionFlags << "\n";
  os << indent << "OcclusionParameters:\n";
  this->Parameters->PrintSelf(os, indent.GetNextIndent());
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "ComputeRayTracedOcclusion: " << (this->ComputeRayTracedOcclusion ? "On" : "Off")
     << "\n";
  os << indent
     << "ComputeNeighbourhoodOcclusion: " << (this->ComputeNeighbourhoodOcclusion ? "On" : "Off")
     << "\n";
  os << indent << "ComputeShadowVisibility: " << (this->ComputeShadowVisibility ? "On" : "Off")
     << "\n";
  os << indent << "BlendMode: " << this->GetBlendModeAsString() << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "OpacityMap: " << this->OpacityMap << "\n";
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "LastMaximumDistance: " << this->LastMaximumDistance << "\n";
  os << indent << "LastNumberOfOcclusionLevels: " << this->LastNumberOfOcclusionLevels << "\n";
}
VTK_ABI_NAMESPACE_END
