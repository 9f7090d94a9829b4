// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing the programs' input path: mutated MetaImage and NRRD files (a
// number swapped for -1, 0, huge or not a number, a line dropped or
// doubled, a byte flipped, the file cut short, a field's word replaced, a
// compressed-data claim) go through vtkVarianceOcclusionCheckVolumeHeader
// and, where it lets them pass, through VTK's reader, with its errors
// observed. A crash or a hang fails (ctest's timeout); so does a reader
// that returns more voxels than the header allowed for.
//
//   vtkVarianceOcclusionInputFuzz DIR ITERATIONS [SEED] [CORPUS_DIR]
//
// The files of CORPUS_DIR (cases that once crashed) go first. Each case is
// written to DIR/case.mha or DIR/case.nrrd, so that a crash leaves it there
// to be added to the corpus. scripts/fuzz.sh runs it for as long as asked.

#include "VolumeCheck/vtkVarianceOcclusionVolumeHeaderCheck.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// Counts errors without printing them.
class vtkFuzzObserver : public vtkCommand
{
public:
  static vtkFuzzObserver* New() { return new vtkFuzzObserver; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Errors; }
  int Errors = 0;
};

std::string Seed(bool nrrd)
{
  std::string voxels;
  for (int i = 0; i < 8 * 8 * 8; ++i)
  {
    voxels += static_cast<char>((i * 7) % 200);
  }
  if (nrrd)
  {
    return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nspacings: 1 1 1\n"
           "encoding: raw\nendian: little\n\n" +
      voxels;
  }
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "CompressedData = False\nElementSpacing = 1 1 1\nDimSize = 8 8 8\n"
         "ElementNumberOfChannels = 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
    voxels;
}

std::string Mutate(std::string file, std::mt19937_64& random)
{
  std::uniform_int_distribution<int> kind(0, 7), count(1, 3);
  const size_t headerEnd = std::min(file.size(),
    file.find("\n\n") != std::string::npos ? file.find("\n\n") + 1 : file.find("LOCAL\n") + 6);
  const char* numbers[] = { "-1", "0", "1", "4", "5", "1000000000", "4294967297",
    "99999999999999999999", "nan", "1e308", "", "2.5", "-2147483648" };
  const char* words[] = { "MET_FLOAT", "MET_NONE", "True", "False", "LOCAL", "LIST", "%d.raw",
    "gzip", "raw", "ascii", "block", "missing.raw" };
  for (int m = count(random); m > 0; --m)
  {
    std::uniform_int_distribution<size_t> at(0, std::max<size_t>(1, headerEnd) - 1);
    std::uniform_int_distribution<size_t> anywhere(0, std::max<size_t>(1, file.size()) - 1);
    switch (kind(random))
    {
      case 0: // a number swapped
      {
        const size_t p = file.find_first_of("0123456789", at(random));
        if (p < headerEnd)
        {
          const size_t e = file.find_first_not_of("0123456789", p);
          file.replace(p, e - p, numbers[random() % (sizeof(numbers) / sizeof(*numbers))]);
        }
        break;
      }
      case 1: // a line dropped
      case 2: // a line doubled
      {
        const size_t start = file.rfind('\n', at(random));
        const size_t begin = start == std::string::npos ? 0 : start + 1;
        const size_t end = file.find('\n', begin);
        if (end != std::string::npos && end < headerEnd)
        {
          const std::string line = file.substr(begin, end - begin + 1);
          file.replace(begin, line.size(), kind(random) % 2 ? std::string() : line + line);
        }
        break;
      }
      case 3: // a byte flipped
        if (!file.empty())
        {
          file[anywhere(random)] ^= static_cast<char>(1 << (random() % 8));
        }
        break;
      case 4: // cut short
        file.resize(anywhere(random));
        break;
      case 5: // a value's word replaced
      {
        const size_t p = file.find_first_of("=:", at(random));
        const size_t e = file.find('\n', p);
        if (p < headerEnd && e != std::string::npos)
        {
          file.replace(p + 1, e - p - 1,
            std::string(" ") + words[random() % (sizeof(words) / sizeof(*words))]);
        }
        break;
      }
      case 6: // compressed, with a size claim
      {
        const size_t p = file.find("CompressedData = False");
        if (p != std::string::npos)
        {
          file.replace(p, 22,
            "CompressedData = True\nCompressedDataSize = " + std::to_string(random() % 100000));
        }
        break;
      }
      default: // a field appended to the header
      {
        const size_t p = at(random);
        const size_t start = file.rfind('\n', p);
        file.insert(start == std::string::npos ? 0 : start + 1,
          std::string(random() % 2 ? "DimSize = " : "sizes: ") +
            numbers[random() % (sizeof(numbers) / sizeof(*numbers))] + " 8 8\n");
        break;
      }
    }
  }
  return file;
}

/// One file through the check and, if it passes, the reader.
void Read(const std::string& path, int& checked, int& read)
{
  const double budget = 64.0 * 1024 * 1024;
  if (!vtkVarianceOcclusionCheckVolumeHeader(path, budget).empty())
  {
    ++checked;
    return;
  }
  const bool nrrd = vtksys::SystemTools::GetFilenameLastExtension(path) == ".nrrd";
  vtkSmartPointer<vtkImageReader2> reader;
  if (nrrd)
  {
    reader = vtkSmartPointer<vtkNrrdReader>::New();
  }
  else
  {
    reader = vtkSmartPointer<vtkMetaImageReader>::New();
  }
  vtkNew<vtkFuzzObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (scalars && static_cast<double>(scalars->GetDataSize()) * scalars->GetDataTypeSize() > budget)
  {
    std::printf("FAILED %s: the reader returned more than the header allowed\n", path.c_str());
    std::exit(EXIT_FAILURE);
  }
  ++read;
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s DIR ITERATIONS [SEED] [CORPUS_DIR]\n", argv[0]);
    return EXIT_FAILURE;
  }
  vtkObject::GlobalWarningDisplayOff(); // the readers' complaints are expected
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  const std::string dir = argv[1];
  const int iterations = std::atoi(argv[2]);
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  vtksys::SystemTools::MakeDirectory(dir);
  int checked = 0, read = 0, corpus = 0;
  if (argc > 4)
  {
    vtksys::Directory files;
    files.Load(argv[4]);
    for (unsigned long f = 0; f < files.GetNumberOfFiles(); ++f)
    {
      const std::string name = files.GetFile(f);
      if (name != "." && name != ".." && name != "README.md")
      {
        Read(std::string(argv[4]) + "/" + name, checked, read);
        ++corpus;
      }
    }
  }
  std::mt19937_64 random(seed);
  for (int i = 0; i < iterations; ++i)
  {
    const bool nrrd = i % 2 == 1;
    const std::string path = dir + (nrrd ? "/case.nrrd" : "/case.mha");
    std::ofstream(path, std::ios::binary) << Mutate(Seed(nrrd), random);
    Read(path, checked, read);
  }
  std::printf("input fuzz: %d corpus files and %d mutated files, %d refused by the header check, "
              "%d read; no crash\n",
    corpus, iterations, checked, read);
  return EXIT_SUCCESS;
}
