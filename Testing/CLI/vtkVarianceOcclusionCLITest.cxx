// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Test driver of the example programs, two commands:
//
//   write-volumes DIR
//     Writes a small synthetic scene in every format the viewer reads, and
//     the bad inputs it must refuse.
//   run [--fail] [--stdout RE] [--stderr RE] [--image PNG --baseline PNG]
//       [--threshold T] [--temp DIR] [--needs PATH] -- PROGRAM ARGS...
//     Runs PROGRAM and checks that it exited normally (never a crash), with
//     status 0 (or, with --fail, non-zero and exactly one line on stderr),
//     that stdout and stderr match the regular expressions, and that the
//     image it wrote matches the baseline by VTK's image comparison. Exits
//     77 (ctest SKIP_RETURN_CODE) when PATH is missing.

#include "vtkVarianceOcclusionSceneSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageWriter.h"
#include "vtkMetaImageWriter.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"

#include <vtksys/CommandLineArguments.hxx>
#include <vtksys/Process.h>
#include <vtksys/RegularExpression.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int SkipReturnCode = 77;

bool WriteText(const std::string& path, const std::string& text)
{
  std::ofstream file(path, std::ios::binary);
  file << text;
  return static_cast<bool>(file);
}

// NRRD has no VTK writer: a header by hand, attached ("\n\n" then the raw
// bytes) or detached (.nhdr naming a data file).
bool WriteNrrd(const std::string& path, vtkImageData* image, bool detached)
{
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  const std::string dataName = vtksys::SystemTools::GetFilenameName(path) + ".raw";
  char header[512];
  std::snprintf(header, sizeof(header),
    "NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nspacings: %.17g %.17g %.17g\n"
    "encoding: raw\n%s\n",
    dims[0], dims[1], dims[2], spacing[0], spacing[1], spacing[2],
    detached ? ("data file: " + dataName + "\n").c_str() : "");
  auto* voxels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const std::string bytes(reinterpret_cast<const char*>(voxels->GetPointer(0)),
    static_cast<size_t>(voxels->GetNumberOfValues()));
  if (detached)
  {
    return WriteText(path, header) &&
      WriteText(vtksys::SystemTools::GetFilenamePath(path) + "/" + dataName, bytes);
  }
  return WriteText(path, std::string(header) + bytes);
}

// DICOM has no VTK writer either: one file a slice, by hand, with the few
// elements vtkDICOMImageReader needs. File meta in explicit VR, the data set
// in implicit VR little endian, 16-bit unsigned pixels.
void AppendElement(std::string& out, int group, int element, const std::string& value,
  const char* explicitVR = nullptr)
{
  auto append16 = [&out](unsigned v)
  {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>((v >> 8) & 0xff));
  };
  std::string padded = value;
  if (padded.size() % 2)
  {
    padded.push_back(explicitVR && std::string(explicitVR) == "UI" ? '\0' : ' ');
  }
  append16(group);
  append16(element);
  if (explicitVR)
  {
    out.append(explicitVR, 2);
    append16(static_cast<unsigned>(padded.size()));
  }
  else
  {
    append16(static_cast<unsigned>(padded.size() & 0xffff));
    append16(static_cast<unsigned>(padded.size() >> 16));
  }
  out += padded;
}

std::string UnsignedShort(unsigned value)
{
  return std::string{ static_cast<char>(value & 0xff), static_cast<char>(value >> 8) };
}

bool WriteDicomSeries(const std::string& dir, vtkImageData* image)
{
  vtksys::SystemTools::MakeDirectory(dir);
  int dims[3];
  double spacing[3], origin[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  auto* voxels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  char number[128];
  bool ok = true;
  for (int k = 0; k < dims[2]; ++k)
  {
    std::string file(128, '\0');
    file += "DICM";
    AppendElement(file, 0x0002, 0x0010, "1.2.840.10008.1.2", "UI"); // implicit VR LE
    AppendElement(file, 0x0008, 0x0060, "CT");
    std::snprintf(number, sizeof(number), "%.10g", spacing[2]);
    AppendElement(file, 0x0018, 0x0050, number);
    AppendElement(file, 0x0020, 0x000e, "1.2.826.0.1.3680043.2.1125.1");
    AppendElement(file, 0x0020, 0x0013, std::to_string(k + 1));
    std::snprintf(number, sizeof(number), "%.10g\\%.10g\\%.10g", origin[0], origin[1],
      origin[2] + k * spacing[2]);
    AppendElement(file, 0x0020, 0x0032, number);
    AppendElement(file, 0x0020, 0x0037, "1\\0\\0\\0\\1\\0");
    AppendElement(file, 0x0028, 0x0002, UnsignedShort(1));
    AppendElement(file, 0x0028, 0x0004, "MONOCHROME2");
    AppendElement(file, 0x0028, 0x0010, UnsignedShort(dims[1]));
    AppendElement(file, 0x0028, 0x0011, UnsignedShort(dims[0]));
    std::snprintf(number, sizeof(number), "%.10g\\%.10g", spacing[1], spacing[0]);
    AppendElement(file, 0x0028, 0x0030, number);
    AppendElement(file, 0x0028, 0x0100, UnsignedShort(16));
    AppendElement(file, 0x0028, 0x0101, UnsignedShort(16));
    AppendElement(file, 0x0028, 0x0102, UnsignedShort(15));
    AppendElement(file, 0x0028, 0x0103, UnsignedShort(0));
    std::string pixels;
    const unsigned char* slice = voxels->GetPointer(static_cast<vtkIdType>(k) * dims[0] * dims[1]);
    for (int i = 0; i < dims[0] * dims[1]; ++i)
    {
      pixels += UnsignedShort(slice[i]);
    }
    AppendElement(file, 0x7fe0, 0x0010, pixels);
    std::snprintf(number, sizeof(number), "/slice%03d.dcm", k);
    ok &= WriteText(dir + number, file);
  }
  return ok;
}

int WriteVolumes(const std::string& dir)
{
  vtksys::SystemTools::MakeDirectory(dir);
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(24);
  scene->Update();
  vtkImageData* image = scene->GetOutput();

  vtkNew<vtkMetaImageWriter> meta;
  meta->SetInputData(image);
  meta->SetFileName((dir + "/scene.mha").c_str());
  meta->Write();
  vtkNew<vtkXMLImageDataWriter> xml;
  xml->SetInputData(image);
  xml->SetFileName((dir + "/scene.vti").c_str());
  xml->Write();
  // Raw voxels, x fastest, with no header.
  vtkNew<vtkImageWriter> raw;
  raw->SetInputData(image);
  raw->SetFileDimensionality(3);
  raw->SetFileName((dir + "/scene.raw").c_str());
  raw->Write();
  bool ok = meta->GetErrorCode() == 0 && xml->GetErrorCode() == 0 && raw->GetErrorCode() == 0;
  ok &= WriteNrrd(dir + "/scene.nrrd", image, false);
  ok &= WriteNrrd(dir + "/scene.nhdr", image, true);
  ok &= WriteDicomSeries(dir + "/dicom", image);
  vtksys::SystemTools::MakeDirectory(dir + "/empty-folder");

  // Bad inputs: no voxels, one value everywhere, a header whose data is
  // missing, and a format nobody reads.
  vtkNew<vtkImageData> empty;
  xml->SetInputData(empty);
  xml->SetFileName((dir + "/empty.vti").c_str());
  xml->Write();
  vtkNew<vtkImageData> constant;
  constant->SetDimensions(8, 8, 8);
  constant->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  constant->GetPointData()->GetScalars()->Fill(7.0);
  meta->SetInputData(constant);
  meta->SetFileName((dir + "/constant.mha").c_str());
  meta->Write();
  ok &= WriteText(dir + "/corrupt.mha",
    "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_UCHAR\n"
    "ElementDataFile = missing.raw\n");
  ok &= WriteText(dir + "/truncated.raw", std::string(100, '\0'));

  // Hostile headers: each must be refused in one line, before any reader
  // allocates by it (VTK's readers overflow, abort or allocate gigabytes).
  const std::string uchar16 =
    "ObjectType = Image\nNDims = 3\nDimSize = 16 16 16\nElementType = MET_UCHAR\n";
  ok &= WriteText(dir + "/ndims4.mha",
    "ObjectType = Image\nNDims = 4\nDimSize = 8 8 8 2\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n" +
      std::string(1024, '\x10'));
  std::string noise(4096, '\0');
  unsigned state = 12345;
  for (char& c : noise)
  {
    state = state * 1103515245u + 12345u;
    c = static_cast<char>(state >> 24);
  }
  ok &= WriteText(dir + "/random.mha", noise);
  ok &= WriteText(dir + "/huge.mha",
    "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n" +
      std::string(64, '\0'));
  ok &= WriteText(dir + "/negative.mha",
    "ObjectType = Image\nNDims = 3\nDimSize = -5 8 8\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n" +
      std::string(64, '\0'));
  ok &= WriteText(dir + "/compressed-size.mha",
    uchar16 + "CompressedData = True\nCompressedDataSize = 99999999999\nElementDataFile = LOCAL\n" +
      std::string(64, '\x78'));
  ok &= WriteText(
    dir + "/truncated.mha", uchar16 + "ElementDataFile = LOCAL\n" + std::string(100, '\0'));
  // 5.4 GB declared, 32 KiB there.
  ok &= WriteText(dir + "/five-gigabytes.mha",
    "ObjectType = Image\nNDims = 3\nDimSize = 2048 2048 1280\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n" +
      std::string(32768, '\0'));
  ok &= WriteText(dir + "/channels.mha",
    uchar16 + "ElementNumberOfChannels = 1000\nElementDataFile = LOCAL\n" + std::string(64, '\0'));
  ok &= WriteText(dir + "/dimension5.nrrd",
    "NRRD0004\ntype: uchar\ndimension: 5\nsizes: 2 2 2 2 2\nencoding: raw\n\n" +
      std::string(32, '\0'));
  ok &= WriteText(dir + "/truncated.nrrd",
    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n\n" +
      std::string(100, '\0'));

  // Two components, the scene first: the automatic isovalue must be the
  // scene's.
  vtkNew<vtkImageData> pair;
  pair->SetDimensions(image->GetDimensions());
  pair->SetSpacing(image->GetSpacing());
  pair->SetOrigin(image->GetOrigin());
  pair->AllocateScalars(VTK_UNSIGNED_CHAR, 2);
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
  {
    pair->GetPointData()->GetScalars()->SetComponent(
      t, 0, image->GetPointData()->GetScalars()->GetComponent(t, 0));
    pair->GetPointData()->GetScalars()->SetComponent(t, 1, (t * 37) % 251);
  }
  xml->SetInputData(pair);
  xml->SetFileName((dir + "/two-components.vti").c_str());
  xml->Write();
  ok &= WriteText(dir + "/unknown.xyz", "not a volume\n");

  double spacing[3];
  image->GetSpacing(spacing);
  std::printf("wrote the test volumes to %s (24^3 uint8, spacing %g)\n", dir.c_str(), spacing[0]);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkTesting forgives differences below about 100 levels (summed over RGB)
// and one-pixel shifts: a changed light or isovalue passes it. Rendering is
// deterministic on this platform, so also require that at most 0.1% of the
// pixels differ by more than 8 levels in any channel, from the baseline or
// from one of its alternates (NAME_1.png, NAME_2.png, ... as vtkTesting
// takes them: where VTK's own lighting draws differently, each VTK has one).
bool StrictlyEqualToOne(const std::string& imageFile, const std::string& baselineFile);
bool StrictlyEqual(const std::string& imageFile, const std::string& baselineFile)
{
  const std::string stem = baselineFile.substr(0, baselineFile.size() - 4);
  std::string candidate = baselineFile;
  for (int alternate = 1; vtksys::SystemTools::FileExists(candidate); ++alternate)
  {
    std::printf("%s: ", vtksys::SystemTools::GetFilenameName(candidate).c_str());
    if (StrictlyEqualToOne(imageFile, candidate))
    {
      return true;
    }
    candidate = stem + "_" + std::to_string(alternate) + ".png";
  }
  return false;
}

bool StrictlyEqualToOne(const std::string& imageFile, const std::string& baselineFile)
{
  vtkNew<vtkPNGReader> image, baseline;
  image->SetFileName(imageFile.c_str());
  baseline->SetFileName(baselineFile.c_str());
  image->Update();
  baseline->Update();
  vtkDataArray* a = image->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = baseline->GetOutput()->GetPointData()->GetScalars();
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    std::printf("FAIL: the image and its baseline differ in size\n");
    return false;
  }
  const int components =
    std::min(3, std::min(a->GetNumberOfComponents(), b->GetNumberOfComponents()));
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      if (std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)) > 8.0)
      {
        ++differing;
        break;
      }
    }
  }
  std::printf("%lld of %lld pixels differ from the baseline by more than 8 levels\n",
    static_cast<long long>(differing), static_cast<long long>(a->GetNumberOfTuples()));
  return differing <= a->GetNumberOfTuples() / 1000;
}

struct RunOptions
{
  bool Fail = false;
  std::string Stdout, Stderr, Image, Baseline, Temp, Needs;
  double Threshold = 0.15;
};

int Run(const RunOptions& options, const std::vector<const char*>& command)
{
  if (!options.Needs.empty() && !vtksys::SystemTools::FileExists(options.Needs))
  {
    std::printf("skip: %s is missing\n", options.Needs.c_str());
    return SkipReturnCode;
  }
  if (!options.Image.empty())
  {
    vtksys::SystemTools::RemoveFile(options.Image);
  }
  std::vector<const char*> argv = command;
  argv.push_back(nullptr);
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, argv.data());
  vtksysProcess_Execute(process);
  std::string out, err;
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(process, &data, &length, nullptr)) != 0)
  {
    (pipe == vtksysProcess_Pipe_STDOUT ? out : err).append(data, length);
  }
  vtksysProcess_WaitForExit(process, nullptr);
  const int state = vtksysProcess_GetState(process);
  const int exitValue = vtksysProcess_GetExitValue(process);
  const std::string exception =
    state == vtksysProcess_State_Exception ? vtksysProcess_GetExceptionString(process) : "";
  vtksysProcess_Delete(process);
  std::printf("--- stdout\n%s--- stderr\n%s---\n", out.c_str(), err.c_str());

  bool ok = true;
  if (state != vtksysProcess_State_Exited)
  {
    std::printf("FAIL: the program did not exit normally %s\n", exception.c_str());
    return EXIT_FAILURE;
  }
  if (options.Fail)
  {
    const size_t newline = err.find('\n');
    const bool oneLine = !err.empty() && newline == err.size() - 1;
    if (exitValue == 0 || !oneLine)
    {
      std::printf("FAIL: expected a non-zero exit and one line on stderr, got %d and %d bytes\n",
        exitValue, static_cast<int>(err.size()));
      ok = false;
    }
  }
  else if (exitValue != 0)
  {
    std::printf("FAIL: exit status %d\n", exitValue);
    ok = false;
  }
  const std::pair<const std::string*, const std::string*> checks[] = { { &options.Stdout, &out },
    { &options.Stderr, &err } };
  for (const auto& check : checks)
  {
    // One line, so that ".*" spans lines (vtksys's "." stops at a newline).
    std::string text = *check.second;
    std::replace(text.begin(), text.end(), '\n', ' ');
    vtksys::RegularExpression expression;
    if (!check.first->empty() && (!expression.compile(*check.first) || !expression.find(text)))
    {
      std::printf("FAIL: output does not match '%s'\n", check.first->c_str());
      ok = false;
    }
  }
  if (ok && !options.Baseline.empty())
  {
    vtksys::SystemTools::MakeDirectory(options.Temp);
    vtkNew<vtkTesting> testing;
    testing->AddArgument("-V");
    testing->AddArgument(options.Baseline.c_str());
    testing->AddArgument("-T");
    testing->AddArgument(options.Temp.c_str());
    ok = testing->RegressionTest(options.Image, options.Threshold) == vtkTesting::PASSED;
    ok = ok && StrictlyEqual(options.Image, options.Baseline);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc == 3 && std::string(argv[1]) == "write-volumes")
  {
    return WriteVolumes(argv[2]);
  }
  // Everything after "--" is the command; the driver's options come before.
  int separator = 1;
  while (separator < argc && std::string(argv[separator]) != "--")
  {
    ++separator;
  }
  if (argc < 2 || std::string(argv[1]) != "run" || separator >= argc - 1)
  {
    std::fprintf(
      stderr, "usage: %s write-volumes DIR | run [options] -- PROGRAM ARGS...\n", argv[0]);
    return EXIT_FAILURE;
  }
  RunOptions options;
  using argT = vtksys::CommandLineArguments;
  argT args;
  args.Initialize(separator - 1, argv + 1);
  args.AddBooleanArgument("--fail", &options.Fail, "expect a non-zero exit");
  args.AddArgument("--stdout", argT::SPACE_ARGUMENT, &options.Stdout, "regex on stdout");
  args.AddArgument("--stderr", argT::SPACE_ARGUMENT, &options.Stderr, "regex on stderr");
  args.AddArgument("--image", argT::SPACE_ARGUMENT, &options.Image, "the PNG written");
  args.AddArgument("--baseline", argT::SPACE_ARGUMENT, &options.Baseline, "its baseline");
  args.AddArgument("--threshold", argT::SPACE_ARGUMENT, &options.Threshold, "image threshold");
  args.AddArgument("--temp", argT::SPACE_ARGUMENT, &options.Temp, "where differences go");
  args.AddArgument("--needs", argT::SPACE_ARGUMENT, &options.Needs, "skip unless this exists");
  if (!args.Parse())
  {
    std::fprintf(stderr, "bad driver option %s\n", argv[args.GetLastArgument() + 1]);
    return EXIT_FAILURE;
  }
  return Run(options, std::vector<const char*>(argv + separator + 1, argv + argc));
}
