// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// What the fidelity report's tables share: the options, the comparison of
// two pictures, the cases and their transfer functions, and the tables kept
// in files of their own.

#ifndef vtkVarianceOcclusionFidelityReport_h
#define vtkVarianceOcclusionFidelityReport_h

#include "vtkSmartPointer.h"
#include "vtkVarianceOcclusionParameters.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkRenderer;
class vtkVarianceOcclusionReferenceRenderer;
class vtkVarianceOcclusionVolumeMapper;
class vtkVolumeProperty;

namespace vtkVarianceOcclusionFidelity
{
struct Options
{
  std::string DataDirectory; // --data
  std::string OutputDirectory = ".";
  int Size = 128; // pixels of each square panel
  int Rays = 256;
  // The default row's parameters, and the mapper's: the library's defaults
  // with the options.
  vtkSmartPointer<vtkVarianceOcclusionParameters> Defaults =
    vtkSmartPointer<vtkVarianceOcclusionParameters>::New();
  bool CpuOnly = false;
  bool Json = false;
  bool NoDvr = false;    // --no-dvr
  bool DvrOnly = false;  // --dvr-only
  bool OpenOnly = false; // --open-only
  int DvrRays = 32;
  int DvrSize = 64;
  std::vector<std::pair<std::string, double>> Cases;
};

struct Metrics
{
  std::string Name;
  int Pixels = 0;
  double RMSE = 0.0, MAE = 0.0, Largest = 0.0, FractionOver = 0.0, MeanSigned = 0.0, Pearson = 0.0;
};

/// The statistics of a - b over the pixels where mask is set.
Metrics Compare(const std::string& name, const std::vector<float>& a, const std::vector<float>& b,
  const std::vector<bool>& mask);

/// The first component of a point data array of the image, per pixel.
std::vector<float> ArrayValues(vtkImageData* image, const char* name);

/// A camera looking at the volume's centre from the front, above and to the
/// right, framing its bounding sphere.
void FrameVolume(vtkCamera* camera, vtkImageData* volume);

/// The volume of a case: the synthetic scene, or a scan read from the data
/// folder (nullptr when it cannot be read).
vtkSmartPointer<vtkImageData> LoadCase(const std::string& name, const Options& options);

/// The median, NaN for no values.
double Median(std::vector<double> values);

/// A case of the composite blend mode: the data and the data values of its
/// bone-and-tissue transfer function.
struct DvrCase
{
  std::string Name;
  double Tissue, TissuePeak, Bone, BonePeak;
};

/// The DVR table's cases: scene, engine and foot.
std::vector<DvrCase> DvrCases();

/// A bone-and-tissue transfer function for the case: tissue, translucent,
/// from Tissue to Bone; bone, nearly opaque, from BonePeak. Unshaded.
vtkSmartPointer<vtkVolumeProperty> BoneAndTissue(const DvrCase& entry, vtkImageData* volume);

/// The mapper's composite picture over black, size x size, seen by the
/// camera under the lights that addLights adds: the RGB bytes, the bottom
/// row first; empty where the window could not be read. The mapper comes
/// with its parameters and output mode set.
std::vector<unsigned char> RenderComposite(vtkImageData* volume, vtkVolumeProperty* property,
  vtkCamera* camera, int size, vtkVarianceOcclusionVolumeMapper* mapper, double sampleDistance,
  const std::function<void(vtkRenderer*)>& addLights);

/// The reference renderer in the composite blend mode, on the volume with
/// the property and parameters, seen by the camera: size x size pixels,
/// rays per sample (or per visible surface).
vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer> NewCompositeReference(vtkImageData* volume,
  vtkVolumeProperty* property, vtkCamera* camera, vtkVarianceOcclusionParameters* parameters,
  int size, int rays);

/// The open-surface table (vtkVarianceOcclusionFidelityOpenSurfaces.cxx):
/// the brightness of what the rays call open, with occlusion and soft
/// shadows against Phong, under the light kit and the headlight. Returns
/// the cases that failed.
int RunOpenSurfaceTable(const Options& options, bool gpu);
} // namespace vtkVarianceOcclusionFidelity

#endif
