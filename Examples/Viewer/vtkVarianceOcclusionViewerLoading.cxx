// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionViewerLoading.h"

#include "vtkVarianceOcclusionViewerOptions.h"

#include "vtkVarianceOcclusionSceneSource.h"

#include "vtkVarianceOcclusionCliErrorObserver.h"
#include "vtkVarianceOcclusionCliProgress.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkDICOMImageReader.h"
#include "vtkDataArray.h"
#include "vtkImageAccumulate.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageReader2.h"
#include "vtkImageThreshold.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkTimerLog.h"
#include "vtkXMLImageDataReader.h"

#include "VolumeCheck/vtkVarianceOcclusionVolumeHeaderCheck.h"

#include <vtksys/SystemInformation.hxx>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
// Holds back what a reader writes to std::cout and std::cerr itself
// (MetaIO and the DICOM parser do) while it is in scope.
class StreamSilencer
{
public:
  StreamSilencer()
    : Out(std::cout.rdbuf(this->Sink.rdbuf()))
    , Err(std::cerr.rdbuf(this->Sink.rdbuf()))
  {
  }
  ~StreamSilencer() { this->Restore(); }
  void Restore()
  {
    std::cout.rdbuf(this->Out);
    std::cerr.rdbuf(this->Err);
  }
  // The first line held back, if any.
  std::string FirstLine()
  {
    std::string line;
    while (line.empty() && std::getline(this->Sink, line))
    {
    }
    return line;
  }
  StreamSilencer(const StreamSilencer&) = delete;
  StreamSilencer& operator=(const StreamSilencer&) = delete;

private:
  std::stringstream Sink;
  std::streambuf* Out;
  std::streambuf* Err;
};

//------------------------------------------------------------------------------
/// The bytes the input's voxels may take: --memory-limit, or half the
/// physical memory.
double MemoryBudget(const vtkVarianceOcclusionViewerOptions& options)
{
  if (options.MemoryLimit > 0.0)
  {
    return options.MemoryLimit * 1024.0 * 1024.0;
  }
  vtksys::SystemInformation system;
  system.RunMemoryCheck();
  const double physical = static_cast<double>(system.GetTotalPhysicalMemory()); // MiB
  return 0.5 * (physical > 0.0 ? physical : 4096.0) * 1024.0 * 1024.0;
}

// The reader for a file or folder, chosen by its extension; nullptr with the
// reason in failure.
vtkSmartPointer<vtkAlgorithm> MakeReader(
  const vtkVarianceOcclusionViewerOptions& options, std::string& failure)
{
  const std::string& path = options.Input;
  if (!vtksys::SystemTools::FileExists(path))
  {
    failure = "cannot read '" + path + "': no such file or folder";
    return nullptr;
  }
  // The header before the reader: VTK's readers allocate and index by it.
  const std::string problem = vtkVarianceOcclusionCheckVolumeHeader(path, MemoryBudget(options));
  if (!problem.empty())
  {
    failure = "cannot read: " + problem;
    return nullptr;
  }
  if (options.RawDimensions[0] > 0)
  {
    const int type = options.RawType;
    const std::vector<double>& d = options.RawDimensions;
    const double bytes =
      options.RawHeaderSize + d[0] * d[1] * d[2] * vtkDataArray::GetDataTypeSize(type);
    const double fileBytes = static_cast<double>(vtksys::SystemTools::FileLength(path));
    if (d[0] < 1 || d[1] < 1 || d[2] < 1 || d[0] != std::floor(d[0]) || d[1] != std::floor(d[1]) ||
      d[2] != std::floor(d[2]))
    {
      failure = "--raw-dims expects three positive integers";
      return nullptr;
    }
    if (bytes > MemoryBudget(options))
    {
      failure = "--raw-dims declares more voxels than the memory budget (--memory-limit)";
      return nullptr;
    }
    if (fileBytes < bytes)
    {
      char message[256];
      std::snprintf(message, sizeof(message), "%g x %g x %g %s needs %.0f bytes, the file has %.0f",
        d[0], d[1], d[2], vtkVarianceOcclusionCliWords::RawType().GetWord(type), bytes, fileBytes);
      failure = "cannot read '" + path + "' as raw: " + message;
      return nullptr;
    }
    vtkNew<vtkImageReader2> reader;
    reader->SetFileName(path.c_str());
    reader->SetFileDimensionality(3);
    reader->SetDataExtent(
      0, static_cast<int>(d[0]) - 1, 0, static_cast<int>(d[1]) - 1, 0, static_cast<int>(d[2]) - 1);
    reader->SetDataScalarType(type);
    reader->SetDataSpacing(options.RawSpacing.data());
    reader->SetHeaderSize(options.RawHeaderSize);
    reader->SetDataByteOrder(
      options.RawBigEndian ? VTK_FILE_BYTE_ORDER_BIG_ENDIAN : VTK_FILE_BYTE_ORDER_LITTLE_ENDIAN);
    return reader;
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    vtkNew<vtkDICOMImageReader> reader;
    reader->SetDirectoryName(path.c_str());
    return reader;
  }
  const std::string extension =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".mha" || extension == ".mhd")
  {
    reader = vtkSmartPointer<vtkMetaImageReader>::New();
  }
  else if (extension == ".vti")
  {
    reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  }
  else if (extension == ".nrrd" || extension == ".nhdr")
  {
    reader = vtkSmartPointer<vtkNrrdReader>::New();
  }
  else
  {
    failure = "unknown format '" + path +
      "': expected .mha, .mhd, .vti, .nrrd, .nhdr, a DICOM folder, or raw data with --raw-dims";
    return nullptr;
  }
  // vtkImageReader2 and vtkXMLReader both have SetFileName, but no common base.
  if (auto* reader2 = vtkImageReader2::SafeDownCast(reader))
  {
    reader2->SetFileName(path.c_str());
  }
  else
  {
    vtkXMLImageDataReader::SafeDownCast(reader)->SetFileName(path.c_str());
  }
  return reader;
}

bool Refuse(std::string& failure, const std::string& reason)
{
  failure = reason;
  return false;
}
} // namespace

//------------------------------------------------------------------------------
// The isovalue from the histogram: Otsu's method for three classes (the two
// cuts that maximise the variance between the classes' means), and of its
// two thresholds the lower one, the boundary of the lowest values. On CT that
// is air against the object, which two classes miss where a third population
// is large (the bunny scan's out-of-view ring at 65535 takes two-class Otsu's
// cut to 32000). Each threshold is placed midway between the means of the
// classes it separates (where the variance is stationary), not at a bin
// edge, because two-valued data give a plateau of equally good cuts.
double vtkVarianceOcclusionAutomaticIsovalue(vtkImageData* image, const double range[2])
{
  // Bin b is centred on range[0] + b * width: the extremes fall inside
  // (vtkImageAccumulate drops values outside its bins).
  constexpr int bins = 256;
  const double width = (range[1] - range[0]) / (bins - 1);
  vtkNew<vtkImageAccumulate> histogram;
  // The component the mapper draws (0): vtkImageAccumulate bins up to three
  // components jointly, and would count only the tuples whose others fall
  // in their single bin.
  vtkNew<vtkImageExtractComponents> first;
  if (image->GetNumberOfScalarComponents() > 1)
  {
    first->SetInputData(image);
    first->SetComponents(0);
    first->Update();
    image = first->GetOutput();
  }
  histogram->SetInputData(image);
  histogram->SetComponentExtent(0, bins - 1, 0, 0, 0, 0);
  histogram->SetComponentOrigin(range[0], 0.0, 0.0);
  histogram->SetComponentSpacing(width, 1.0, 1.0);
  histogram->Update();
  vtkDataArray* counts = histogram->GetOutput()->GetPointData()->GetScalars();

  // Cumulative weights and first moments: a class [a, b] is O(1).
  std::vector<double> weight(bins + 1, 0.0), moment(bins + 1, 0.0);
  for (int b = 0; b < bins; ++b)
  {
    weight[b + 1] = weight[b] + counts->GetTuple1(b);
    moment[b + 1] = moment[b] + b * counts->GetTuple1(b);
  }
  // Classes [0, t1], [t1 + 1, t2], [t2 + 1, bins - 1]; maximise sum w m^2.
  double best = -1.0, threshold = 0.5 * bins;
  for (int t1 = 0; t1 < bins - 2; ++t1)
  {
    const double w0 = weight[t1 + 1];
    if (w0 == 0.0)
    {
      continue;
    }
    const double m0 = moment[t1 + 1] / w0;
    for (int t2 = t1 + 1; t2 < bins - 1; ++t2)
    {
      const double w1 = weight[t2 + 1] - w0;
      const double w2 = weight[bins] - weight[t2 + 1];
      if (w1 == 0.0 || w2 == 0.0)
      {
        continue;
      }
      const double m1 = (moment[t2 + 1] - moment[t1 + 1]) / w1;
      const double m2 = (moment[bins] - moment[t2 + 1]) / w2;
      const double between = w0 * m0 * m0 + w1 * m1 * m1 + w2 * m2 * m2;
      if (between > best)
      {
        best = between;
        threshold = 0.5 * (m0 + m1);
      }
    }
  }
  return range[0] + threshold * width;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionLoadViewerVolume(const vtkVarianceOcclusionViewerOptions& options,
  vtkVarianceOcclusionViewerVolume& volume, std::string& failure)
{
  std::string& name = volume.Name;
  vtkNew<vtkTimerLog> timer;
  vtkNew<vtkVarianceOcclusionCliErrorObserver> errors;
  vtkNew<vtkVarianceOcclusionCliProgress> loadProgress;
  vtkSmartPointer<vtkAlgorithm> source;
  if (options.Input.empty())
  {
    auto scene = vtkSmartPointer<vtkVarianceOcclusionSceneSource>::New();
    scene->SetResolution(options.SceneResolution);
    source = scene;
    name = "synthetic scene";
    volume.NaturalIsovalue = 0.5 * (scene->GetInsideValue() + scene->GetOutsideValue());
  }
  else
  {
    source = MakeReader(options, failure);
    if (!source)
    {
      return false;
    }
    name = options.Input;
  }
  errors->Watch(source);
  loadProgress->Watch(source, "loading");
  timer->StartTimer();
  StreamSilencer silence;
  source->Update();
  silence.Restore();
  timer->StopTimer();
  volume.Seconds = timer->GetElapsedTime();
  loadProgress->EndLine();
  // Some readers only say on std::cerr that they failed (MetaIO with its
  // data file missing returns zeros): what they said explains a bad result.
  const std::string readerSaid = silence.FirstLine();
  vtkSmartPointer<vtkImageData> image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  double* range = volume.Range;
  if (scalars)
  {
    scalars->GetRange(range, 0);
  }
  const bool unusable = !scalars || !(range[1] > range[0]);
  if (!errors->GetMessage().empty() || source->GetErrorCode() != 0 ||
    (unusable && !readerSaid.empty()))
  {
    const bool dicom = vtkDICOMImageReader::SafeDownCast(source) != nullptr;
    const std::string said = !errors->GetMessage().empty() ? errors->GetMessage()
      : !readerSaid.empty()                                ? readerSaid
                                                           : std::string();
    return Refuse(failure,
      "cannot read '" + name + "': " +
        (dicom ? "no readable DICOM series in the folder" + (said.empty() ? "" : " (" + said + ")")
               : (said.empty() ? std::string("read error") : said)));
  }
  // Scanners mark the voxels outside their field of view with a high value,
  // which would wall the object in; --mask-above turns them into the lowest.
  vtkNew<vtkImageThreshold> mask;
  if (!std::isnan(options.MaskAbove) && !unusable)
  {
    mask->SetInputData(image);
    mask->ThresholdByUpper(options.MaskAbove);
    mask->ReplaceInOn();
    mask->SetInValue(range[0]);
    mask->ReplaceOutOff();
    mask->Update();
    image = mask->GetOutput();
    scalars = image->GetPointData()->GetScalars();
    scalars->GetRange(range, 0);
  }
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!scalars || scalars->GetNumberOfTuples() == 0 || image->GetNumberOfPoints() == 0)
  {
    return Refuse(failure, "'" + name + "' holds an empty volume (no voxels)");
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return Refuse(failure,
      "'" + name + "' is not a volume: " + std::to_string(dims[0]) + " x " +
        std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " voxels");
  }
  if (!(range[1] > range[0]))
  {
    char value[64];
    std::snprintf(value, sizeof(value), "%g", range[0]);
    return Refuse(
      failure, "'" + name + "' is constant (every voxel " + value + "): it has no isosurface");
  }
  double spacing[3];
  image->GetSpacing(spacing);
  std::printf("%s: %d x %d x %d %s, spacing %g %g %g, range [%g, %g], loaded in %.0f ms\n",
    name.c_str(), dims[0], dims[1], dims[2], scalars->GetDataTypeAsString(), spacing[0], spacing[1],
    spacing[2], range[0], range[1], 1000.0 * volume.Seconds);
  volume.Image = image;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionChooseViewerIsovalue(const vtkVarianceOcclusionViewerOptions& options,
  const vtkVarianceOcclusionViewerVolume& volume, double& isovalue, std::string& failure)
{
  const double* range = volume.Range;
  isovalue = options.Isovalue;
  if (std::isnan(isovalue) && !std::isnan(volume.NaturalIsovalue))
  {
    // The scene ramps from outside to inside: its shapes' boundaries lie at
    // the middle value.
    isovalue = volume.NaturalIsovalue;
    std::printf("isovalue %g: midway between the scene's outside and inside values\n", isovalue);
  }
  else if (std::isnan(isovalue))
  {
    isovalue = vtkVarianceOcclusionAutomaticIsovalue(volume.Image, range);
    std::printf("isovalue %g: the lower of Otsu's thresholds for three classes of the histogram "
                "(set one with --isovalue)\n",
      isovalue);
  }
  else if (!(isovalue > range[0] && isovalue < range[1]))
  {
    char message[128];
    std::snprintf(message, sizeof(message), "isovalue %g is outside the data range (%g, %g)",
      isovalue, range[0], range[1]);
    return Refuse(failure, message);
  }
  else
  {
    std::printf("isovalue %g\n", isovalue);
  }
  return true;
}
