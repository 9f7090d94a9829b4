// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionVolumeHeaderCheck.h"

#include "vtk_zlib.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace
{
/// Headers are short: a longer run of text without its end is no header.
constexpr size_t MaximumHeaderSize = 1 << 16;
/// Each axis of a volume VTK can index with int, and no more channels than
/// the ray caster renders.
constexpr double MaximumAxisSize = 2147483647.0;
constexpr int MaximumComponents = 4;

std::string Lower(std::string text)
{
  for (char& c : text)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

std::string Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r");
  const size_t last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

/// Whole numbers in text, all of them, or false.
bool Integers(const std::string& text, std::vector<double>& values)
{
  std::istringstream stream(text);
  std::string word;
  values.clear();
  while (stream >> word)
  {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value) || value != std::floor(value))
    {
      return false;
    }
    values.push_back(value);
  }
  return !values.empty();
}

/// Finite numbers in text, count of them, or false.
bool Reals(const std::string& text, size_t count)
{
  std::istringstream stream(text);
  std::string word;
  size_t found = 0;
  while (stream >> word)
  {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
    {
      return false;
    }
    ++found;
  }
  return found == count;
}

std::string Number(double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f", value);
  return text;
}

std::string MiB(double bytes)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f MiB", bytes / (1024.0 * 1024.0));
  return text;
}

/// The header's text up to and including the line for which isLast is
/// true, or an error; offset is where the data begins.
std::string ReadHeader(const std::string& path, const std::string& format,
  bool (*isLast)(const std::string& line), std::vector<std::string>& lines, size_t& offset)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    return "cannot open '" + path + "'";
  }
  std::string line;
  offset = 0;
  char c;
  while (file.get(c))
  {
    ++offset;
    if (offset > MaximumHeaderSize)
    {
      return "'" + path + "' is not a " + format + " file: no end of header in its first 64 KiB";
    }
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n')
    {
      lines.push_back(Trim(line));
      if (isLast(lines.back()))
      {
        return std::string();
      }
      line.clear();
    }
    else if (u < 0x20 && c != '\t' && c != '\r')
    {
      return "'" + path + "' is not a " + format + " file: binary data in its header";
    }
    else
    {
      line += c;
    }
  }
  lines.push_back(Trim(line));
  if (isLast(lines.back()))
  {
    return std::string();
  }
  return "'" + path + "' is not a " + format + " file: its header has no end";
}

int ElementSize(const std::string& type)
{
  static const std::map<std::string, int> sizes = { { "met_char", 1 }, { "met_uchar", 1 },
    { "met_short", 2 }, { "met_ushort", 2 }, { "met_int", 4 }, { "met_uint", 4 }, { "met_long", 4 },
    { "met_ulong", 4 }, { "met_long_long", 8 }, { "met_ulong_long", 8 }, { "met_float", 4 },
    { "met_double", 8 }, { "signed char", 1 }, { "int8", 1 }, { "int8_t", 1 }, { "uchar", 1 },
    { "unsigned char", 1 }, { "uint8", 1 }, { "uint8_t", 1 }, { "short", 2 }, { "short int", 2 },
    { "signed short", 2 }, { "signed short int", 2 }, { "int16", 2 }, { "int16_t", 2 },
    { "ushort", 2 }, { "unsigned short", 2 }, { "unsigned short int", 2 }, { "uint16", 2 },
    { "uint16_t", 2 }, { "int", 4 }, { "signed int", 4 }, { "int32", 4 }, { "int32_t", 4 },
    { "uint", 4 }, { "unsigned int", 4 }, { "uint32", 4 }, { "uint32_t", 4 }, { "longlong", 8 },
    { "long long", 8 }, { "long long int", 8 }, { "signed long long", 8 },
    { "signed long long int", 8 }, { "int64", 8 }, { "int64_t", 8 }, { "ulonglong", 8 },
    { "unsigned long long", 8 }, { "unsigned long long int", 8 }, { "uint64", 8 },
    { "uint64_t", 8 }, { "float", 4 }, { "double", 8 } };
  const auto found = sizes.find(Lower(type));
  return found == sizes.end() ? 0 : found->second;
}

/// Dimensions, components and element size: the voxels' bytes, or an error.
std::string CheckVoxels(const std::string& path, const std::vector<double>& sizes,
  double components, int elementSize, double memoryBudget, double& bytes)
{
  double voxels = components;
  for (double size : sizes)
  {
    if (!(size >= 1.0 && size <= MaximumAxisSize))
    {
      return "'" + path + "' declares a size of " + Number(size) + " voxels along an axis";
    }
    if (size < 2.0)
    {
      return "'" + path + "' is not a volume: 1 voxel along an axis";
    }
    voxels *= size;
  }
  bytes = voxels * elementSize;
  if (!(bytes <= memoryBudget))
  {
    return "'" + path + "' declares " + MiB(bytes) + " of voxels, more than the memory budget of " +
      MiB(memoryBudget) + " (--memory-limit)";
  }
  return std::string();
}

/**
 * How many bytes the zlib or gzip stream of length bytes at offset in file
 * inflates to, up to limit; -1 where it is no such stream. MetaIO reads a
 * short stream into the voxels it allocated and reports nothing, so the
 * check must count.
 */
double InflatedSize(const std::string& file, size_t offset, double length, double limit)
{
  std::ifstream stream(file, std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(offset));
  z_stream inflater{};
  if (!stream || inflateInit2(&inflater, 15 + 32) != Z_OK) // 32: zlib or gzip header
  {
    return -1.0;
  }
  std::vector<unsigned char> input(1 << 16), output(1 << 16);
  double inflated = 0.0, remaining = length;
  int status = Z_OK;
  while (status != Z_STREAM_END && inflated <= limit)
  {
    if (inflater.avail_in == 0)
    {
      const std::streamsize want =
        static_cast<std::streamsize>(std::min(remaining, static_cast<double>(input.size())));
      stream.read(reinterpret_cast<char*>(input.data()), want);
      const std::streamsize got = stream.gcount();
      if (got <= 0)
      {
        break; // the stream ends before its end marker
      }
      remaining -= static_cast<double>(got);
      inflater.next_in = input.data();
      inflater.avail_in = static_cast<uInt>(got);
    }
    inflater.next_out = output.data();
    inflater.avail_out = static_cast<uInt>(output.size());
    status = inflate(&inflater, Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
    {
      inflated = inflated > 0.0 ? inflated : -1.0;
      break;
    }
    inflated += static_cast<double>(output.size() - inflater.avail_out);
  }
  inflateEnd(&inflater);
  return inflated;
}

/// The data the header points at: in the file itself from offset, or in
/// another file. Compressed data must be there, no larger than declared, and
/// inflate to all the voxels; raw data must be all there.
std::string CheckData(const std::string& path, const std::string& dataFile, size_t offset,
  double bytes, bool compressed, double compressedSize)
{
  std::string source = path;
  double available = 0.0;
  const double fileLength = static_cast<double>(vtksys::SystemTools::FileLength(path));
  size_t dataOffset = offset;
  if (dataFile.empty())
  {
    available = fileLength - static_cast<double>(offset);
  }
  else
  {
    source = vtksys::SystemTools::FileIsFullPath(dataFile)
      ? dataFile
      : vtksys::SystemTools::GetFilenamePath(path) + "/" + dataFile;
    if (!vtksys::SystemTools::FileExists(source) || vtksys::SystemTools::FileIsDirectory(source))
    {
      return "'" + path + "' names a data file '" + dataFile + "' that does not exist";
    }
    available = static_cast<double>(vtksys::SystemTools::FileLength(source));
    dataOffset = 0;
  }
  if (compressed)
  {
    if (!(available > 0.0))
    {
      return "'" + source + "' holds no compressed data";
    }
    if (compressedSize >= 0.0 && compressedSize > available)
    {
      return "'" + path + "' declares " + Number(compressedSize) +
        " compressed bytes, the file holds " + Number(available);
    }
    // MetaIO reads CompressedDataSize bytes where declared, else the rest.
    const double length = compressedSize >= 0.0 ? compressedSize : available;
    const double inflated = InflatedSize(source, dataOffset, length, bytes);
    if (inflated < 0.0)
    {
      return "'" + source + "' holds no zlib stream where its compressed data should be";
    }
    if (inflated < bytes)
    {
      return "'" + path + "' declares " + Number(bytes) + " bytes of voxels, its compressed data " +
        "inflates to " + Number(inflated) + ": truncated";
    }
    return std::string();
  }
  if (available < bytes)
  {
    return "'" + path + "' declares " + Number(bytes) + " bytes of voxels, the file holds " +
      Number(std::max(available, 0.0)) + ": truncated";
  }
  return std::string();
}

bool IsMetaImageDataLine(const std::string& line)
{
  return line.compare(0, 15, "ElementDataFile") == 0;
}

std::string CheckMetaImage(const std::string& path, double memoryBudget)
{
  std::vector<std::string> lines;
  size_t offset = 0;
  std::string error = ReadHeader(path, "MetaImage", IsMetaImageDataLine, lines, offset);
  if (!error.empty())
  {
    return error;
  }
  std::map<std::string, std::string> fields;
  std::vector<double> values;
  for (const std::string& line : lines)
  {
    const size_t equals = line.find('=');
    if (line.empty())
    {
      continue;
    }
    if (equals == std::string::npos)
    {
      return "'" + path + "' is not a MetaImage file: '" + line.substr(0, 40) + "' is no field";
    }
    // MetaIO matches field names exactly: so does the check.
    const std::string key = Trim(line.substr(0, equals));
    if (fields.count(key))
    {
      return "'" + path + "' has the field " + key.substr(0, 40) + " twice";
    }
    fields[key] = Trim(line.substr(equals + 1));
  }
  // MetaIO reads these whatever else the header says (it allocates
  // CompressedDataSize bytes even for uncompressed data).
  for (const char* flag :
    { "BinaryData", "CompressedData", "BinaryDataByteOrderMSB", "ElementByteOrderMSB" })
  {
    if (fields.count(flag) && fields[flag] != "True" && fields[flag] != "False")
    {
      return "'" + path + "' has " + flag + " = '" + fields[flag].substr(0, 20) +
        "': True or False";
    }
  }
  for (const char* vector :
    { "ElementSpacing", "ElementSize", "Offset", "Position", "Origin", "CenterOfRotation" })
  {
    if (fields.count(vector) && !Reals(fields[vector], 3))
    {
      return "'" + path + "' needs three numbers in " + vector + ", has '" +
        fields[vector].substr(0, 40) + "'";
    }
  }
  for (const char* matrix : { "TransformMatrix", "Rotation", "Orientation" })
  {
    if (fields.count(matrix) && !Reals(fields[matrix], 9))
    {
      return "'" + path + "' needs nine numbers in " + matrix;
    }
  }
  if (fields.count("HeaderSize") &&
    (!Integers(fields["HeaderSize"], values) || values.size() != 1 || values[0] < -1.0 ||
      values[0] > static_cast<double>(vtksys::SystemTools::FileLength(path))))
  {
    return "'" + path + "' declares HeaderSize = " + fields["HeaderSize"].substr(0, 20);
  }
  if (!Integers(fields["NDims"], values) || values.size() != 1)
  {
    return "'" + path + "' has no NDims, or not a whole number";
  }
  const double dimensions = values[0];
  if (dimensions != 3.0)
  {
    return "'" + path + "' has NDims = " + fields["NDims"] + ": only 3-D volumes are read";
  }
  std::vector<double> sizes;
  if (!Integers(fields["DimSize"], sizes) || sizes.size() != 3)
  {
    return "'" + path + "' needs three whole numbers in DimSize, has '" + fields["DimSize"] + "'";
  }
  double components = 1.0;
  if (fields.count("ElementNumberOfChannels"))
  {
    if (!Integers(fields["ElementNumberOfChannels"], values) || values.size() != 1 ||
      values[0] < 1.0 || values[0] > MaximumComponents)
    {
      return "'" + path +
        "' declares ElementNumberOfChannels = " + fields["ElementNumberOfChannels"] +
        ": 1 to 4 are read";
    }
    components = values[0];
  }
  const int elementSize = ElementSize(fields["ElementType"]);
  if (elementSize == 0)
  {
    return "'" + path + "' has an unknown ElementType '" + fields["ElementType"] + "'";
  }
  double bytes = 0.0;
  error = CheckVoxels(path, sizes, components, elementSize, memoryBudget, bytes);
  if (!error.empty())
  {
    return error;
  }
  const std::string dataFile = fields["ElementDataFile"];
  if (Lower(dataFile) == "list" || dataFile.find('%') != std::string::npos ||
    dataFile.find(' ') != std::string::npos)
  {
    return std::string(); // a list of slice files: the reader checks them
  }
  const bool compressed = Lower(fields["CompressedData"]) == "true";
  double compressedSize = -1.0;
  if (fields.count("CompressedDataSize"))
  {
    if (!Integers(fields["CompressedDataSize"], values) || values.size() != 1 || values[0] < 1.0)
    {
      return "'" + path + "' declares CompressedDataSize = " + fields["CompressedDataSize"];
    }
    compressedSize = values[0];
  }
  if (compressedSize >= 0.0 && !compressed)
  {
    // MetaIO allocates it anyway.
    const double available =
      static_cast<double>(vtksys::SystemTools::FileLength(path)) - static_cast<double>(offset);
    if (compressedSize > available)
    {
      return "'" + path + "' declares " + Number(compressedSize) +
        " compressed bytes, the file holds " + Number(available);
    }
  }
  return CheckData(path, Lower(dataFile) == "local" ? std::string() : dataFile, offset, bytes,
    compressed, compressedSize);
}

bool IsNrrdField(const std::string& key)
{
  static const char* const known[] = { "type", "dimension", "sizes", "spacings", "encoding",
    "endian", "data file", "datafile", "space", "space dimension", "space directions",
    "space origin", "space units", "measurement frame", "kinds", "centers", "centerings", "labels",
    "units", "content", "thicknesses", "axis mins", "axismins", "axis maxs", "axismaxs",
    "byte skip", "byteskip", "line skip", "lineskip", "sample units", "sampleunits", "old min",
    "oldmin", "old max", "oldmax", "min", "max", "number", "block size", "blocksize" };
  for (const char* name : known)
  {
    if (key == name)
    {
      return true;
    }
  }
  return false;
}

/// A NRRD vector, "(x,y,z)": numbers between parentheses, split by commas.
bool IsNrrdVector(const std::string& text)
{
  const std::string vector = Trim(text);
  if (vector.size() < 2 || vector.front() != '(' || vector.back() != ')')
  {
    return false;
  }
  std::string inner = vector.substr(1, vector.size() - 2);
  for (char& c : inner)
  {
    c = c == ',' ? ' ' : c;
  }
  std::istringstream stream(inner);
  std::string word;
  size_t count = 0;
  while (stream >> word)
  {
    count += Reals(word, 1) ? 1 : 0;
  }
  return count > 0 && Reals(inner, count) &&
    std::count(vector.begin(), vector.end(), ',') + 1 == static_cast<long>(count);
}

/**
 * The NRRD fields VTK's reader parses as numbers, checked before it sees
 * them: VTK 9.6's reader takes each parse as a success and aborts the
 * process (an assertion in its vendored scnlib) on a word that is not a
 * number. Empty when they all hold numbers.
 */
std::string CheckNrrdNumbers(const std::string& path, std::map<std::string, std::string>& fields)
{
  if (fields.count("spacings"))
  {
    std::istringstream stream(fields["spacings"]);
    std::string word;
    while (stream >> word)
    {
      if (!Reals(word, 1) && Lower(word) != "nan")
      {
        return "'" + path + "' has spacings '" + fields["spacings"].substr(0, 40) +
          "': numbers or nan";
      }
    }
  }
  std::vector<double> values;
  if (fields.count("space dimension") &&
    (!Integers(fields["space dimension"], values) || values.size() != 1))
  {
    return "'" + path + "' has space dimension '" + fields["space dimension"].substr(0, 20) +
      "': a whole number";
  }
  if (fields.count("space origin") && !IsNrrdVector(fields["space origin"]))
  {
    return "'" + path + "' has space origin '" + fields["space origin"].substr(0, 40) +
      "': a vector such as (0,0,0)";
  }
  if (fields.count("space directions"))
  {
    std::istringstream stream(fields["space directions"]);
    std::string word;
    while (stream >> word)
    {
      if (word != "none" && !IsNrrdVector(word))
      {
        return "'" + path + "' has space directions '" + fields["space directions"].substr(0, 40) +
          "': vectors such as (1,0,0), or none";
      }
    }
  }
  return std::string();
}

bool IsNrrdEnd(const std::string& line)
{
  return line.empty();
}

std::string CheckNrrd(const std::string& path, double memoryBudget)
{
  std::vector<std::string> lines;
  size_t offset = 0;
  std::string error = ReadHeader(path, "NRRD", IsNrrdEnd, lines, offset);
  const bool detachedHeader = !error.empty() && error.find("has no end") != std::string::npos;
  if (!error.empty() && !detachedHeader)
  {
    return error;
  }
  if (lines.empty() || lines[0].compare(0, 7, "NRRD000") != 0)
  {
    return "'" + path + "' is not a NRRD file: it does not start with NRRD000";
  }
  std::map<std::string, std::string> fields;
  for (size_t i = 1; i < lines.size(); ++i)
  {
    const std::string& line = lines[i];
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    const size_t pair = line.find(":=");
    if (pair != std::string::npos)
    {
      continue; // a key/value pair, which the reader keeps as text
    }
    // "<field>: <description>", as VTK's reader splits it: exact names, a
    // colon and a space.
    const size_t colon = line.find(": ");
    const std::string key = colon == std::string::npos ? line : line.substr(0, colon);
    if (colon == std::string::npos || !IsNrrdField(key))
    {
      return "'" + path + "' has a NRRD line '" + line.substr(0, 40) +
        "' that is no field VTK reads";
    }
    if (fields.count(key))
    {
      return "'" + path + "' has the NRRD field '" + key + "' twice";
    }
    if (key != "dimension" && key != "type" && key != "encoding" && key != "endian" &&
      key.find("data") != 0 && key != "content" && !fields.count("dimension"))
    {
      return "'" + path + "' gives '" + key + "' before its dimension";
    }
    fields[key] = Trim(line.substr(colon + 2));
  }
  error = CheckNrrdNumbers(path, fields);
  if (!error.empty())
  {
    return error;
  }
  std::vector<double> values;
  if (!Integers(fields["dimension"], values) || values.size() != 1 ||
    (values[0] != 3.0 && values[0] != 4.0))
  {
    return "'" + path + "' has dimension '" + fields["dimension"] +
      "': 3-D volumes (or 4 with components first) are read";
  }
  const size_t dimension = static_cast<size_t>(values[0]);
  std::vector<double> sizes;
  if (!Integers(fields["sizes"], sizes) || sizes.size() != dimension)
  {
    return "'" + path + "' needs " + Number(double(dimension)) + " whole numbers in sizes, has '" +
      fields["sizes"] + "'";
  }
  double components = 1.0;
  if (dimension == 4)
  {
    components = sizes[0];
    if (components < 1.0 || components > MaximumComponents)
    {
      return "'" + path + "' declares " + Number(components) + " components: 1 to 4 are read";
    }
    sizes.erase(sizes.begin());
  }
  const int elementSize = ElementSize(fields["type"]);
  if (elementSize == 0)
  {
    return "'" + path + "' has an unknown type '" + fields["type"] + "'";
  }
  double bytes = 0.0;
  error = CheckVoxels(path, sizes, components, elementSize, memoryBudget, bytes);
  if (!error.empty())
  {
    return error;
  }
  const std::string encoding = Lower(fields["encoding"]);
  std::string dataFile = fields.count("data file") ? fields["data file"] : fields["datafile"];
  if (dataFile.find(' ') != std::string::npos || Lower(dataFile) == "list")
  {
    return std::string(); // a list or pattern of files: the reader checks them
  }
  if (dataFile.empty() && detachedHeader)
  {
    return "'" + path + "' is not a NRRD file: its header has no end and names no data file";
  }
  if (encoding == "raw")
  {
    return CheckData(path, dataFile, offset, bytes, false, -1.0);
  }
  if (encoding == "gzip" || encoding == "gz")
  {
    return CheckData(path, dataFile, offset, bytes, true, -1.0);
  }
  return "'" + path + "' has encoding '" + fields["encoding"] + "': raw and gzip are read";
}
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionCheckVolumeHeader(const std::string& path, double memoryBudget)
{
  const std::string extension = Lower(vtksys::SystemTools::GetFilenameLastExtension(path));
  if (extension == ".mha" || extension == ".mhd")
  {
    return CheckMetaImage(path, memoryBudget);
  }
  if (extension == ".nrrd" || extension == ".nhdr")
  {
    return CheckNrrd(path, memoryBudget);
  }
  return std::string();
}
