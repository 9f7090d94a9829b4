// vtkVarianceOcclusionViewer: renders the isosurface of a volume with
// variance occlusion map ambient occlusion (Penner and Mitchell 2008), to a
// PNG or in a window. With no input file it renders the built-in synthetic
// scene. Run with --help for the options.
//
// Errors end the program with one line on stderr and a non-zero exit:
// VTK's own multi-line messages are caught by observers, and the readers'
// direct writes to std::cerr are held back while they read.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"
#include "vtkVarianceOcclusionExampleProperty.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliErrorObserver.h"
#include "vtkVarianceOcclusionCliMedian.h"
#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliProgress.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkDICOMImageReader.h"
#include "vtkDataArray.h"
#include "vtkImageAccumulate.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageThreshold.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLight.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"

#include "VolumeCheck/vtkVarianceOcclusionVolumeHeaderCheck.h"

#include <vtksys/SystemInformation.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
struct Options
{
  std::string Input;
  double MemoryLimit = 0.0; // MiB for the voxels; 0: half the physical memory
  std::vector<double> RawDimensions{ 0, 0, 0 }; // 0: not raw
  int RawType = VTK_UNSIGNED_CHAR;
  std::vector<double> RawSpacing{ 1.0, 1.0, 1.0 };
  int RawHeaderSize = 0;
  bool RawBigEndian = false;
  int SceneResolution = 128;
  double MaskAbove = std::nan("");

  double Isovalue = std::nan("");
  double SampleDistance = 0.0;

  bool NoOcclusion = false;
  double Strength = 1.0;
  int Levels = 4;
  double OffsetScale = 2.0;
  int Combine = vtkVarianceOcclusionVolumeMapper::CombineMaximum;
  int ThresholdMode = vtkVarianceOcclusionVolumeMapper::ThresholdHalfVoxelBelow;
  double ThresholdValue = 0.0; // of ThresholdFixedValue
  int Bound = vtkVarianceOcclusionVolumeMapper::BoundChebyshev;
  bool ViewDependent = false;

  int ShadowMode = vtkVarianceOcclusionVolumeMapper::ShadowNone;
  double LightSize = 0.1;
  double ShadowStrength = 1.0;
  std::vector<double> Light{ -0.4, 1.0, -0.2 };

  int View = vtkVarianceOcclusionVolumeMapper::OutputShaded;
  int Size[2] = { 512, 512 };
  double Azimuth = 35.0;
  double Elevation = 30.0;
  double Zoom = 1.15;
  double Roll = 0.0;
  std::string Output;
  bool Interactive = false;
  std::string Record;
  std::string Play;
  int Frames = 5;
};

// The message of the first failure; main prints it as one line.
std::string Failure;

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

// The reader for a file or folder, chosen by its extension; nullptr with the
// reason in Failure.
/// The bytes the input's voxels may take: --memory-limit, or half the
/// physical memory.
double MemoryBudget(const Options& options)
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

vtkSmartPointer<vtkAlgorithm> MakeReader(const Options& options)
{
  const std::string& path = options.Input;
  if (!vtksys::SystemTools::FileExists(path))
  {
    Failure = "cannot read '" + path + "': no such file or folder";
    return nullptr;
  }
  // The header before the reader: VTK's readers allocate and index by it.
  const std::string problem = vtkVarianceOcclusionCheckVolumeHeader(path, MemoryBudget(options));
  if (!problem.empty())
  {
    Failure = "cannot read: " + problem;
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
      Failure = "--raw-dims expects three positive integers";
      return nullptr;
    }
    if (bytes > MemoryBudget(options))
    {
      Failure = "--raw-dims declares more voxels than the memory budget (--memory-limit)";
      return nullptr;
    }
    if (fileBytes < bytes)
    {
      char message[256];
      std::snprintf(message, sizeof(message), "%g x %g x %g %s needs %.0f bytes, the file has %.0f",
        d[0], d[1], d[2],
        vtkVarianceOcclusionCliWords::RawType().GetWord(type), bytes, fileBytes);
      Failure = "cannot read '" + path + "' as raw: " + message;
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
    Failure = "unknown format '" + path +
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

//------------------------------------------------------------------------------
// The isovalue from the histogram: Otsu's method for three classes (the two
// cuts that maximise the variance between the classes' means), and of its
// two thresholds the lower one, the boundary of the lowest values. On CT that
// is air against the object, which two classes miss where a third population
// is large (the bunny scan's out-of-view ring at 65535 takes two-class Otsu's
// cut to 32000). Each threshold is placed midway between the means of the
// classes it separates (where the variance is stationary), not at a bin
// edge, because two-valued data give a plateau of equally good cuts.
double AutomaticIsovalue(vtkImageData* image, const double range[2])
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
// What the keys change, shared by the interactor style and the observers.
struct ViewerState
{
  vtkVarianceOcclusionVolumeMapper* Mapper = nullptr;
  vtkVolumeProperty* Property = nullptr;
  vtkTextActor* Help = nullptr;
  vtkTextActor* Status = nullptr;
  double Range[2] = { 0.0, 1.0 };
  double Isovalue = 0.0;
  double SampleDistance = 1.0;
  double FrameStart = 0.0;
  double FrameSeconds = 0.0;
  bool Moving = false;
  std::vector<double> MovingFrames;
};

const char* const ViewNames[] = { "shaded", "occlusion only", "shadow only" };

std::string StatusText(const ViewerState& state)
{
  char text[256];
  std::snprintf(text, sizeof(text), "isovalue %g   occlusion %s   shadows %s   view %s   %.0f ms",
    state.Isovalue, state.Mapper->GetAmbientOcclusion() ? "on" : "off",
    vtkVarianceOcclusionCliWords::Shadows().GetWord(state.Mapper->GetShadowMode()), ViewNames[state.Mapper->GetOutputMode()],
    1000.0 * state.FrameSeconds);
  return text;
}

// Trackball camera plus the viewer's keys; the style's own keys stay.
class vtkVarianceOcclusionViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkVarianceOcclusionViewerStyle* New();
  vtkTypeMacro(vtkVarianceOcclusionViewerStyle, vtkInteractorStyleTrackballCamera);

  void OnChar() override
  {
    vtkRenderWindowInteractor* interactor = this->GetInteractor();
    const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
    ViewerState& s = *this->State;
    const double step = (s.Range[1] - s.Range[0]) / 100.0;
    if (key == "o")
    {
      s.Mapper->SetAmbientOcclusion(!s.Mapper->GetAmbientOcclusion());
      std::printf("occlusion %s\n", s.Mapper->GetAmbientOcclusion() ? "on" : "off");
    }
    else if (key == "s")
    {
      s.Mapper->SetShadowMode((s.Mapper->GetShadowMode() + 1) % 3);
      std::printf("shadows %s\n", vtkVarianceOcclusionCliWords::Shadows().GetWord(s.Mapper->GetShadowMode()));
    }
    else if (key == "v")
    {
      s.Mapper->SetOutputMode((s.Mapper->GetOutputMode() + 1) % 3);
      std::printf("view %s\n", ViewNames[s.Mapper->GetOutputMode()]);
    }
    else if (key == "Up" || key == "plus" || key == "equal" || key == "Down" || key == "minus")
    {
      const bool up = key == "Up" || key == "plus" || key == "equal";
      const double value = s.Isovalue + (up ? step : -step);
      if (value > s.Range[0] && value < s.Range[1])
      {
        s.Isovalue = value;
        s.Property->GetIsoSurfaceValues()->SetValue(0, value);
        std::printf("isovalue %g\n", value);
      }
    }
    else if (key == "h" || key == "question")
    {
      s.Help->SetVisibility(!s.Help->GetVisibility());
      std::printf("help %s\n", s.Help->GetVisibility() ? "shown" : "hidden");
    }
    else
    {
      // 'q'/'e' quit, 'r' resets the camera, ...
      this->Superclass::OnChar();
      return;
    }
    interactor->Render();
  }

  ViewerState* State = nullptr;
};
vtkStandardNewMacro(vtkVarianceOcclusionViewerStyle);

// Coarser sampling while the camera moves; the full rate when it stops.
// The frame rate reached while moving is printed when it stops.
constexpr double MovingStepFactor = 3.0;
void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* state = static_cast<ViewerState*>(clientData);
  state->Moving = event == vtkCommand::StartInteractionEvent;
  state->Mapper->SetSampleDistance(
    state->Moving ? MovingStepFactor * state->SampleDistance : state->SampleDistance);
  if (!state->Moving && !state->MovingFrames.empty())
  {
    std::printf("moved: %d frames, median %.0f ms at a %gx longer ray step\n",
      static_cast<int>(state->MovingFrames.size()), 1000.0 * vtkVarianceOcclusionCliMedian(state->MovingFrames),
      MovingStepFactor);
  }
  state->MovingFrames.clear();
}

// Frame time, measured around each render and shown in the status line.
void OnRender(vtkObject* caller, unsigned long event, void* clientData, void*)
{
  auto* state = static_cast<ViewerState*>(clientData);
  if (event == vtkCommand::StartEvent)
  {
    state->FrameStart = vtkTimerLog::GetUniversalTime();
    return;
  }
  static_cast<vtkRenderWindow*>(caller)->WaitForCompletion();
  state->FrameSeconds = vtkTimerLog::GetUniversalTime() - state->FrameStart;
  if (state->Moving)
  {
    state->MovingFrames.push_back(state->FrameSeconds);
  }
  // Shown from the next frame on: changing it here would not redraw.
  state->Status->SetInput(StatusText(*state).c_str());
}

const char* const HelpText = "mouse   rotate, pan (shift), zoom (right or wheel)\n"
                             "o       occlusion on / off\n"
                             "s       shadows none / hard / soft\n"
                             "v       view: shaded / occlusion only / shadow only\n"
                             "up +    isovalue up\n"
                             "down -  isovalue down\n"
                             "r       reset the camera\n"
                             "h       this help\n"
                             "q       quit";

} // namespace

//------------------------------------------------------------------------------
// Fills the options from the command line and checks them before anything
// is loaded. Returns -1 to go on, or the exit status after printing the help
// or the error.
int ParseOptions(int argc, char* argv[], Options& options)
{
  using Words = vtkVarianceOcclusionCliWords;
  vtkVarianceOcclusionCliArguments args(argc, argv);
  args.AcceptPositionalArguments(true);
  args.SetUsage("Usage: vtkVarianceOcclusionViewer [options] [volume]\n"
                "Renders an isosurface with variance occlusion map ambient occlusion.\n"
                "volume: .mha/.mhd, .vti, .nrrd/.nhdr, a DICOM series folder, or raw with\n"
                "--raw-dims. Without one: a synthetic scene of concavities and overhangs.\n");
  args.AddNumber("--memory-limit", &options.MemoryLimit,
    "MiB the input's voxels may take; larger inputs are refused before anything is read. "
    "Default: half the physical memory.");
  args.AddNumbers("--raw-dims", &options.RawDimensions,
    "nx,ny,nz: read the input as raw voxels of these dimensions, x fastest.");
  args.AddWord("--raw-type", Words::RawType(), &options.RawType,
    "Raw voxel type: uint8 (default), int8, uint16, int16, uint32, int32, float, double.");
  args.AddNumbers("--raw-spacing", &options.RawSpacing, "sx,sy,sz: raw voxel spacing. Default 1,1,1.");
  args.AddInteger("--raw-header", &options.RawHeaderSize, 0, VTK_INT_MAX,
    "Bytes to skip at the start of a raw file. Default 0.");
  args.AddFlag("--raw-big-endian", &options.RawBigEndian,
    "Raw voxels are big endian (default little endian).");
  args.AddNumber("--mask-above", &options.MaskAbove,
    "Voxels at or above this value become the lowest value (a scanner's out-of-view mark).");
  args.AddInteger("--scene-resolution", &options.SceneResolution, 8, 1024,
    "Samples per axis of the synthetic scene used when no file is given. Default 128.");
  args.AddNumber("--isovalue", &options.Isovalue,
    "Isovalue in data units. Default: from the histogram (Otsu, 3 classes, lower cut).");
  args.AddNumber("--sample-distance", &options.SampleDistance, 0.0, VTK_DOUBLE_MAX,
    "Ray step in world units. Default: the smallest spacing.");
  args.AddFlag("--no-occlusion", &options.NoOcclusion, "Turn ambient occlusion off.");
  args.AddNumber(
    "--strength", &options.Strength, 0.0, 1.0, "Occlusion strength, 0 to 1. Default 1.");
  args.AddInteger("--levels", &options.Levels, 1, 8,
    "Map levels the occlusion samples, 1 to 8. Default 4.");
  args.AddNumber("--offset-scale", &options.OffsetScale,
    "Sample offset along the normal in units of each level's sigma. Default 2.");
  args.AddWord("--combine", Words::Combine(), &options.Combine,
    "How levels combine: max (default) or average.");
  args.AddWordOrNumber("--threshold", Words::Threshold(), &options.ThresholdMode,
    vtkVarianceOcclusionVolumeMapper::ThresholdFixedValue, &options.ThresholdValue,
    "Occluder threshold: half-voxel (default), isovalue, or a value in data units.");
  args.AddWord("--bound", Words::Bound(), &options.Bound,
    "Occlusion bound: chebyshev (default, two moments) or hamburger (four moments).");
  args.AddFlag(
    "--view-dependent", &options.ViewDependent, "View-dependent occlusion (normal + view).");
  args.AddWord("--shadows", Words::Shadows(), &options.ShadowMode,
    "Shadows: none (default), hard or soft.");
  args.AddNumber("--light-size", &options.LightSize, 0.0, VTK_DOUBLE_MAX,
    "Soft shadows: penumbra width per unit of distance from the occluder. Default 0.1.");
  args.AddNumber("--shadow-strength", &options.ShadowStrength, 0.0, 1.0,
    "Shadow strength, 0 to 1. Default 1.");
  args.AddNumbers("--light", &options.Light,
    "x,y,z: direction to the light in camera coordinates (x right, y up, z to the viewer). "
    "Default -0.4,1,-0.2 (above, a little left and behind).");
  args.AddWord("--view", Words::View(), &options.View,
    "What to show: shaded (default), occlusion (1 - occlusion as grey) or shadow.");
  args.AddSize("--size", options.Size, 16, 8192, "w,h (or n for n,n): image size. Default 512,512.");
  args.AddNumber("--azimuth", &options.Azimuth,
    "Camera azimuth in degrees about the volume's z axis. Default 35.");
  args.AddNumber("--elevation", &options.Elevation, "Camera elevation in degrees. Default 30.");
  args.AddNumber("--zoom", &options.Zoom, "Camera zoom after fitting the volume, > 0. Default 1.15.");
  args.AddNumber("--roll", &options.Roll,
    "Camera roll in degrees (180 turns data whose z axis points down upright). Default 0.");
  args.AddString("--output", &options.Output,
    "Write a PNG here. Default variance-occlusion.png unless --interactive.");
  args.AddFlag(
    "--interactive", &options.Interactive, "Open a window (h in it lists the keys).");
  args.AddString("--record", &options.Record,
    "With --interactive: save the mouse and key events to this file.");
  args.AddString("--play", &options.Play,
    "Replay events saved by --record in the window, then write --output and quit.");
  args.AddInteger("--frames", &options.Frames, 0, VTK_INT_MAX,
    "Frames timed after the first one (median printed). Default 5.");
  const int status = args.Parse();
  if (status >= 0)
  {
    return status;
  }
  const std::vector<std::string>& inputs = args.GetPositionalArguments();
  if (inputs.size() > 1)
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "more than one input: '" + inputs[0] + "' and '" + inputs[1] + "'");
  }
  options.Input = inputs.empty() ? "" : inputs[0];

  if (!(options.Zoom > 0))
  {
    return vtkVarianceOcclusionCliProgram::Fail("--zoom expects a number > 0");
  }
  // Debian's VTK draws only through X and aborts without a display.
  if (!vtkVarianceOcclusionCliProgram::HasDisplay())
  {
    return vtkVarianceOcclusionCliProgram::FailWithoutDisplay();
  }
  if (!options.Play.empty() && !vtksys::SystemTools::FileExists(options.Play, true))
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "cannot read the events in '" + options.Play + "': no such file");
  }
  if (options.Output.empty() && !options.Interactive)
  {
    options.Output = "variance-occlusion.png";
  }
  return -1;
}

// What was loaded: the volume (after --mask-above), its name and range.
struct Volume
{
  vtkSmartPointer<vtkImageData> Image;
  std::string Name;
  double Range[2] = { 0.0, 0.0 };
  double Seconds = 0.0;
  double NaturalIsovalue = std::nan(""); // the synthetic scene's own surface
};

bool Refuse(const std::string& reason)
{
  Failure = reason;
  return false;
}

// Reads the input, or makes the synthetic scene, showing progress, and
// refuses what has no isosurface. Returns false with the reason in
// Failure.
bool LoadVolume(const Options& options, Volume& volume)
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
    source = MakeReader(options);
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
  if (!errors->GetMessage().empty() || source->GetErrorCode() != 0 || (unusable && !readerSaid.empty()))
  {
    const bool dicom = vtkDICOMImageReader::SafeDownCast(source) != nullptr;
    const std::string said = !errors->GetMessage().empty() ? errors->GetMessage()
      : !readerSaid.empty()                           ? readerSaid
                                                      : std::string();
    return Refuse("cannot read '" + name + "': " +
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
    return Refuse("'" + name + "' holds an empty volume (no voxels)");
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return Refuse("'" + name + "' is not a volume: " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " voxels");
  }
  if (!(range[1] > range[0]))
  {
    char value[64];
    std::snprintf(value, sizeof(value), "%g", range[0]);
    return Refuse("'" + name + "' is constant (every voxel " + value + "): it has no isosurface");
  }
  double spacing[3];
  image->GetSpacing(spacing);
  std::printf("%s: %d x %d x %d %s, spacing %g %g %g, range [%g, %g], loaded in %.0f ms\n",
    name.c_str(), dims[0], dims[1], dims[2], scalars->GetDataTypeAsString(), spacing[0], spacing[1],
    spacing[2], range[0], range[1], 1000.0 * volume.Seconds);
  volume.Image = image;
  return true;
}

// The window's back buffer as a PNG.
bool WriteImage(vtkRenderWindow* window, const std::string& fileName)
{
  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grabber->GetOutputPort());
  writer->SetFileName(fileName.c_str());
  vtkNew<vtkVarianceOcclusionCliErrorObserver> errors;
  errors->Watch(writer);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !errors->GetMessage().empty())
  {
    return false;
  }
  std::printf("wrote %s\n", vtksys::SystemTools::CollapseFullPath(fileName).c_str());
  return true;
}

// The window: keys, help, frame time, coarser sampling while moving; or the
// replay of an event log. Returns the exit status.
int RunWindow(
  const Options& options, ViewerState& state, vtkRenderer* renderer, vtkRenderWindow* window)
{
  const bool replay = !options.Play.empty();
  vtkNew<vtkTextActor> help;
  help->SetInput(HelpText);
  help->GetTextProperty()->SetFontFamilyToCourier();
  help->GetTextProperty()->SetFontSize(14);
  help->GetTextProperty()->SetVerticalJustificationToTop();
  help->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  help->SetPosition(0.02, 0.98);
  vtkNew<vtkTextActor> status;
  status->SetInput(StatusText(state).c_str());
  status->GetTextProperty()->SetFontSize(14);
  status->SetDisplayPosition(10, 10);
  renderer->AddActor2D(help);
  renderer->AddActor2D(status);
  state.Help = help;
  state.Status = status;

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkVarianceOcclusionViewerStyle> style;
  style->State = &state;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(OnInteraction);
  onInteraction->SetClientData(&state);
  style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  style->AddObserver(vtkCommand::EndInteractionEvent, onInteraction);
  vtkNew<vtkCallbackCommand> onRender;
  onRender->SetCallback(OnRender);
  onRender->SetClientData(&state);
  window->AddObserver(vtkCommand::StartEvent, onRender);
  window->AddObserver(vtkCommand::EndEvent, onRender);
  interactor->Initialize();
  window->Render();

  // Event logs: demos, and tests of the keys and of the interaction.
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  if (replay)
  {
    recorder->SetFileName(options.Play.c_str());
    recorder->Play();
    recorder->Off();
    if (!options.Output.empty() && !WriteImage(window, options.Output))
    {
      return vtkVarianceOcclusionCliProgram::Fail("cannot write '" + options.Output + "'");
    }
    return EXIT_SUCCESS;
  }
  if (!options.Record.empty())
  {
    recorder->SetFileName(options.Record.c_str());
    recorder->On();
    recorder->Record();
  }
  std::printf("window open: press h for the keys, q to quit\n");
  interactor->Start();
  recorder->Stop();
  return EXIT_SUCCESS;
}

namespace
{
int Run(int argc, char* argv[])
{
  Options options;
  const int exitStatus = ParseOptions(argc, argv, options);
  if (exitStatus >= 0)
  {
    return exitStatus;
  }

  // Load.
  Volume loaded;
  if (!LoadVolume(options, loaded))
  {
    return vtkVarianceOcclusionCliProgram::Fail(Failure);
  }
  vtkImageData* image = loaded.Image;
  const double* range = loaded.Range;
  const std::string& name = loaded.Name;
  double spacing[3];
  image->GetSpacing(spacing);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  vtkNew<vtkTimerLog> timer;
  vtkNew<vtkVarianceOcclusionCliErrorObserver> errors;

  // Isovalue.
  double isovalue = options.Isovalue;
  if (std::isnan(isovalue) && !std::isnan(loaded.NaturalIsovalue))
  {
    // The scene ramps from outside to inside: its shapes' boundaries lie at
    // the middle value.
    isovalue = loaded.NaturalIsovalue;
    std::printf("isovalue %g: midway between the scene's outside and inside values\n", isovalue);
  }
  else if (std::isnan(isovalue))
  {
    isovalue = AutomaticIsovalue(image, range);
    std::printf("isovalue %g: the lower of Otsu's thresholds for three classes of the histogram "
                "(set one with --isovalue)\n",
      isovalue);
  }
  else if (!(isovalue > range[0] && isovalue < range[1]))
  {
    char message[128];
    std::snprintf(message, sizeof(message), "isovalue %g is outside the data range (%g, %g)",
      isovalue, range[0], range[1]);
    return vtkVarianceOcclusionCliProgram::Fail(message);
  }
  else
  {
    std::printf("isovalue %g\n", isovalue);
  }

  // Map: built here, with progress, so that the first frame only renders.
  vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
  vtkNew<vtkVarianceOcclusionCliProgress> mapProgress;
  errors->Watch(map);
  mapProgress->Watch(map, "occlusion map");
  map->SetInputData(image);
  timer->StartTimer();
  map->Update();
  timer->StopTimer();
  const double mapSeconds = timer->GetElapsedTime();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    return vtkVarianceOcclusionCliProgram::Fail("cannot build the occlusion map: " + errors->GetMessage());
  }
  std::printf("occlusion map: %d levels, %.1f MiB, built in %.0f ms\n",
    map->GetNumberOfBuiltLevels(), map->GetMapMemorySize() / 1048576.0, 1000.0 * mapSeconds);

  // Mapper and property. A step of one voxel: the mapper refines each hit
  // by bisection, and half a voxel doubles the frame time to change 0.3% of
  // the synthetic scene's pixels.
  const double sampleDistance = options.SampleDistance > 0
    ? options.SampleDistance
    : std::min(spacing[0], std::min(spacing[1], spacing[2]));
  mapper->SetInputData(image);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(sampleDistance);
  mapper->SetAmbientOcclusion(!options.NoOcclusion);
  mapper->SetOcclusionStrength(options.Strength);
  mapper->SetNumberOfOcclusionLevels(std::min(options.Levels, map->GetNumberOfBuiltLevels()));
  mapper->SetOcclusionOffsetScale(options.OffsetScale);
  mapper->SetOcclusionCombineMode(options.Combine);
  mapper->SetOcclusionThresholdMode(options.ThresholdMode);
  mapper->SetOcclusionThresholdValue(options.ThresholdValue);
  mapper->SetOcclusionBound(options.Bound);
  mapper->SetViewDependentOcclusion(options.ViewDependent);
  mapper->SetShadowMode(options.ShadowMode);
  mapper->SetShadowLightSize(options.LightSize);
  mapper->SetShadowStrength(options.ShadowStrength);
  mapper->SetOutputMode(options.View);
  errors->Watch(mapper);

  const double sand[3] = { 0.95, 0.85, 0.65 };
  auto property = vtkVarianceOcclusionOpaqueIsosurface(range, isovalue, sand);
  property->ShadeOn();
  property->SetAmbient(0.35);
  property->SetDiffuse(0.65);
  property->SetSpecular(0.15);
  property->SetSpecularPower(20.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  // Scene: a camera light, so that shadows fall the same way in every view.
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.25, 0.3);
  renderer->AddVolume(volume);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPositional(false);
  light->SetPosition(options.Light.data());
  light->SetFocalPoint(0.0, 0.0, 0.0);
  // With any light but a lone headlight, VTK's ray caster takes the ambient
  // term from the lights' ambient colors (black by default, which leaves
  // shadows black) and not from the material's: the material's color as the
  // light's ambient gives ambient x color, as a headlight does.
  light->SetAmbientColor(sand[0], sand[1], sand[2]);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  // z up, seen from -y, then turned: a three-quarter view of z-up data.
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCamera(volume->GetBounds());
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Roll(options.Roll);
  camera->Zoom(options.Zoom);
  renderer->ResetCameraClippingRange(volume->GetBounds());

  vtkNew<vtkRenderWindow> window;
  window->SetSize(options.Size[0], options.Size[1]);
  window->SetMultiSamples(0);
  const bool replay = !options.Play.empty();
  window->SetOffScreenRendering(!options.Interactive && !replay);
  window->SetWindowName(("vtkVarianceOcclusionViewer: " + name).c_str());
  window->AddRenderer(renderer);
  errors->Watch(window);

  // Frames: the first builds the shaders and uploads the volume and the map.
  timer->StartTimer();
  window->Render();
  window->WaitForCompletion();
  timer->StopTimer();
  const double firstSeconds = timer->GetElapsedTime();
  if (!errors->GetMessage().empty())
  {
    return vtkVarianceOcclusionCliProgram::Fail("rendering failed: " + errors->GetMessage());
  }
  std::vector<double> frameSeconds;
  for (int frame = 0; frame < options.Frames; ++frame)
  {
    timer->StartTimer();
    window->Render();
    window->WaitForCompletion();
    timer->StopTimer();
    frameSeconds.push_back(timer->GetElapsedTime());
  }
  std::printf("time: load %.0f ms, map %.0f ms, first frame %.0f ms", 1000.0 * loaded.Seconds,
    1000.0 * mapSeconds, 1000.0 * firstSeconds);
  if (!frameSeconds.empty())
  {
    std::printf(", per frame %.0f ms (median of %d at %d x %d)", 1000.0 * vtkVarianceOcclusionCliMedian(frameSeconds),
      options.Frames, options.Size[0], options.Size[1]);
  }
  std::printf("\n");

  if (!options.Output.empty() && !replay && !WriteImage(window, options.Output))
  {
    return vtkVarianceOcclusionCliProgram::Fail("cannot write '" + options.Output + "'");
  }
  if (!options.Interactive && !replay)
  {
    return EXIT_SUCCESS;
  }

  // The window.
  ViewerState state;
  state.Mapper = mapper;
  state.Property = property;
  state.Range[0] = range[0];
  state.Range[1] = range[1];
  state.Isovalue = isovalue;
  state.SampleDistance = sampleDistance;
  state.FrameSeconds = frameSeconds.empty() ? firstSeconds : vtkVarianceOcclusionCliMedian(frameSeconds);

  return RunWindow(options, state, renderer, window);
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run("vtkVarianceOcclusionViewer", argc, argv, Run,
    vtkVarianceOcclusionCliProgram::MessagesHidden);
}
