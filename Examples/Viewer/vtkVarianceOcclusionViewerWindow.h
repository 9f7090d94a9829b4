// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionViewerWindow.h
 * @brief   The viewer's window: keys, help, frame time, or the replay of an event log.
 *
 * The keys turn occlusion and shadows on and off, cycle the views and move
 * the isovalue; the camera samples more coarsely while it moves. With
 * --play the window replays a vtkInteractorEventRecorder log, writes
 * --output and returns; with --record it saves one.
 *
 * @sa
 * vtkVarianceOcclusionViewerScene
 */
#ifndef vtkVarianceOcclusionViewerWindow_h
#define vtkVarianceOcclusionViewerWindow_h

class vtkVarianceOcclusionViewerScene;
struct vtkVarianceOcclusionViewerOptions;

/// Opens the window on the scene rendered once; returns the exit status.
int vtkVarianceOcclusionRunViewerWindow(
  const vtkVarianceOcclusionViewerOptions& options, vtkVarianceOcclusionViewerScene& scene);

#endif
