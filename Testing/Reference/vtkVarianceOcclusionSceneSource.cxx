// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionSceneSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionSceneSource);

namespace
{
double Length(double x, double y, double z)
{
  return std::sqrt(x * x + y * y + z * z);
}

double Sphere(const double p[3], double cx, double cy, double cz, double radius)
{
  return Length(p[0] - cx, p[1] - cy, p[2] - cz) - radius;
}

/// Axis-aligned box of half sizes (hx, hy, hz).
double Box(const double p[3], double cx, double cy, double cz, double hx, double hy, double hz)
{
  const double qx = std::abs(p[0] - cx) - hx, qy = std::abs(p[1] - cy) - hy,
               qz = std::abs(p[2] - cz) - hz;
  const double outside = Length(std::max(qx, 0.0), std::max(qy, 0.0), std::max(qz, 0.0));
  return outside + std::min(std::max({ qx, qy, qz }), 0.0);
}

/// Torus in the xy plane.
double Torus(const double p[3], double cx, double cy, double cz, double major, double minor)
{
  const double ring = std::sqrt((p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy)) - major;
  return std::sqrt(ring * ring + (p[2] - cz) * (p[2] - cz)) - minor;
}
} // namespace

//------------------------------------------------------------------------------
vtkVarianceOcclusionSceneSource::vtkVarianceOcclusionSceneSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionSceneSource::GetSignedDistance(const double p[3])
{
  // Floor.
  double d = Box(p, 0.0, 0.0, -0.85, 1.2, 1.2, 0.1);
  // Bowl: the lower half of a spherical shell, resting on the floor.
  const double shell = std::abs(Sphere(p, -0.4, 0.3, -0.2, 0.45)) - 0.05;
  d = std::min(d, std::max(shell, p[2] - (-0.2)));
  // Ball resting in the bowl.
  d = std::min(d, Sphere(p, -0.4, 0.3, -0.36, 0.22));
  // Torus lying on the floor.
  d = std::min(d, Torus(p, 0.45, 0.4, -0.65, 0.28, 0.1));
  // Open box (walls and bottom) with a smaller box inside.
  const double outer = Box(p, 0.35, -0.45, -0.5, 0.3, 0.3, 0.25);
  const double hollow = Box(p, 0.35, -0.45, -0.4, 0.24, 0.24, 0.25);
  d = std::min(d, std::max(outer, -hollow));
  d = std::min(d, Box(p, 0.35, -0.45, -0.55, 0.1, 0.1, 0.12));
  // Slab floating over the floor, held by a post: an overhang for shadows.
  d = std::min(d, Box(p, -0.35, -0.45, 0.25, 0.35, 0.3, 0.05));
  d = std::min(d, Box(p, -0.35, -0.45, -0.3, 0.05, 0.05, 0.55));
  return d;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionSceneSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int n = this->Resolution;
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  const double spacing = 2.0 / (n - 1);
  const double spacings[3] = { spacing, spacing, spacing };
  const double origin[3] = { -1.0, -1.0, -1.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacings, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int n = this->Resolution;
  const double spacing = 2.0 / (n - 1);
  output->SetExtent(0, n - 1, 0, n - 1, 0, n - 1);
  output->SetSpacing(spacing, spacing, spacing);
  output->SetOrigin(-1.0, -1.0, -1.0);
  output->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  output->GetPointData()->GetScalars()->SetName("Density");
  unsigned char* values = static_cast<unsigned char*>(output->GetScalarPointer());
  const double inside = this->InsideValue, outside = this->OutsideValue;
  const bool smooth = this->SmoothEdges;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType k = begin; k < end; ++k)
      {
        for (int j = 0; j < n; ++j)
        {
          for (int i = 0; i < n; ++i)
          {
            const double p[3] = { -1.0 + i * spacing, -1.0 + j * spacing, -1.0 + k * spacing };
            const double d = GetSignedDistance(p);
            // Fraction inside: a linear ramp two voxels wide, centred on d = 0,
            // wide enough that the trilinear field has smooth gradients.
            const double inner = smooth ? std::min(1.0, std::max(0.0, 0.5 - 0.25 * d / spacing))
                                        : (d < 0.0 ? 1.0 : 0.0);
            values[(k * n + j) * n + i] =
              static_cast<unsigned char>(std::lround(outside + (inside - outside) * inner));
          }
        }
      }
    });
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "InsideValue: " << this->InsideValue << "\n";
  os << indent << "OutsideValue: " << this->OutsideValue << "\n";
  os << indent << "SmoothEdges: " << (this->SmoothEdges ? "On" : "Off") << "\n";
}
VTK_ABI_NAMESPACE_END
