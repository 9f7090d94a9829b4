// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionViewerWindow.h"

#include "vtkVarianceOcclusionViewerOptions.h"
#include "vtkVarianceOcclusionViewerScene.h"

#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionCliMedian.h"
#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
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
    state.Isovalue, state.Mapper->GetOcclusionParameters()->GetAmbientOcclusion() ? "on" : "off",
    vtkVarianceOcclusionCliWords::Shadows().GetWord(
      state.Mapper->GetOcclusionParameters()->GetShadowMode()),
    ViewNames[state.Mapper->GetOutputMode()], 1000.0 * state.FrameSeconds);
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
      s.Mapper->GetOcclusionParameters()->SetAmbientOcclusion(
        !s.Mapper->GetOcclusionParameters()->GetAmbientOcclusion());
      std::printf(
        "occlusion %s\n", s.Mapper->GetOcclusionParameters()->GetAmbientOcclusion() ? "on" : "off");
    }
    else if (key == "s")
    {
      s.Mapper->GetOcclusionParameters()->SetShadowMode(
        (s.Mapper->GetOcclusionParameters()->GetShadowMode() + 1) % 3);
      std::printf("shadows %s\n",
        vtkVarianceOcclusionCliWords::Shadows().GetWord(
          s.Mapper->GetOcclusionParameters()->GetShadowMode()));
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
      static_cast<int>(state->MovingFrames.size()),
      1000.0 * vtkVarianceOcclusionCliMedian(state->MovingFrames), MovingStepFactor);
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
int vtkVarianceOcclusionRunViewerWindow(
  const vtkVarianceOcclusionViewerOptions& options, vtkVarianceOcclusionViewerScene& scene)
{
  ViewerState state;
  state.Mapper = scene.GetMapper();
  state.Property = scene.GetProperty();
  state.Range[0] = scene.GetRange()[0];
  state.Range[1] = scene.GetRange()[1];
  state.Isovalue = scene.GetIsovalue();
  state.SampleDistance = scene.GetSampleDistance();
  state.FrameSeconds = scene.GetFrameSeconds();
  vtkRenderer* renderer = scene.GetRenderer();
  vtkRenderWindow* window = scene.GetWindow();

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
    if (!options.Output.empty() && !vtkVarianceOcclusionWriteViewerImage(window, options.Output))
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
