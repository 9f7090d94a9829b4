// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkVarianceOcclusionViewer: renders the isosurface of a volume, or the
// volume itself with --blend composite, with variance occlusion map ambient
// occlusion (Penner and Mitchell 2008) and soft shadows, to a PNG or in a
// window. With no input file it renders the built-in synthetic
// scene. Run with --help for the options.
//
// Errors end the program with one line on stderr and a non-zero exit:
// VTK's own multi-line messages are caught by observers, and the readers'
// direct writes to std::cerr are held back while they read.

#include "vtkVarianceOcclusionViewerLoading.h"
#include "vtkVarianceOcclusionViewerOptions.h"
#include "vtkVarianceOcclusionViewerScene.h"
#include "vtkVarianceOcclusionViewerWindow.h"

#include "vtkVarianceOcclusionCliProgram.h"

#include <cstdlib>
#include <string>

namespace
{
int Run(int argc, char* argv[])
{
  vtkVarianceOcclusionViewerOptions options;
  const int exitStatus = vtkVarianceOcclusionParseViewerOptions(argc, argv, options);
  if (exitStatus >= 0)
  {
    return exitStatus;
  }
  vtkVarianceOcclusionViewerVolume volume;
  double isovalue = 0.0;
  std::string failure;
  vtkVarianceOcclusionViewerScene scene;
  // Composite blending draws no isosurface: no isovalue to choose.
  const bool composite = options.Blend == vtkVolumeMapper::COMPOSITE_BLEND;
  if (!vtkVarianceOcclusionLoadViewerVolume(options, volume, failure) ||
    (!composite && !vtkVarianceOcclusionChooseViewerIsovalue(options, volume, isovalue, failure)) ||
    !scene.BuildMap(volume.Image, failure) || !scene.SetUp(options, volume, isovalue, failure))
  {
    return vtkVarianceOcclusionCliProgram::Fail(failure);
  }
  if (!scene.Render(options, volume.Seconds, failure))
  {
    return vtkVarianceOcclusionCliProgram::Fail(failure);
  }
  // With --play the window replays, then writes the image.
  const bool replay = !options.Play.empty();
  if (!options.Output.empty() && !replay &&
    !vtkVarianceOcclusionWriteViewerImage(scene.GetWindow(), options.Output))
  {
    return vtkVarianceOcclusionCliProgram::Fail("cannot write '" + options.Output + "'");
  }
  if (!options.Interactive && !replay)
  {
    return EXIT_SUCCESS;
  }
  return vtkVarianceOcclusionRunViewerWindow(options, scene);
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run(
    "vtkVarianceOcclusionViewer", argc, argv, Run, vtkVarianceOcclusionCliProgram::MessagesHidden);
}
