// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionViewerTransfer.h
 * @brief   The viewer's transfer functions for composite blending: the
 *          presets and ParaView color-map JSON files.
 *
 * A preset is defined in Hounsfield units when the data look like CT in
 * Hounsfield units (the range starts at or below -500 and ends at or above
 * 500), and otherwise at fractions of the data range (uint8 CT, the
 * synthetic scene): see vtkVarianceOcclusionViewerPresetHelp. A color map
 * file is what ParaView's "Export color map" writes: a JSON array of
 * objects (the first is used; a lone object is accepted too) with
 * "RGBPoints" [x, r, g, b, ...] in data units, optional "Points"
 * [x, opacity, midpoint, sharpness, ...] and optional "ColorSpace" (RGB,
 * HSV, Lab, CIELAB, Diverging, Lab/CIEDE2000 or Step). Without "Points" the
 * opacity is the preset's.
 *
 * @sa
 * vtkVarianceOcclusionViewerScene.h
 */
#ifndef vtkVarianceOcclusionViewerTransfer_h
#define vtkVarianceOcclusionViewerTransfer_h

#include "vtkVarianceOcclusionCliWordTable.h"

#include <string>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

/// The presets' indices and their --preset words.
enum vtkVarianceOcclusionViewerPreset
{
  vtkVarianceOcclusionViewerPresetBone = 0,
  vtkVarianceOcclusionViewerPresetSkinAndBone = 1
};
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionViewerPresetWords();

/// The --preset help text, with the values of every preset.
const char* vtkVarianceOcclusionViewerPresetHelp();

/// Fills color and opacity with the preset scaled to range. Returns a
/// description of the scaling ("Hounsfield units" or "fractions of the
/// range").
std::string vtkVarianceOcclusionViewerApplyPreset(int preset, const double range[2],
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);

/**
 * Reads a ParaView color map JSON file into color and, when the file has
 * "Points", opacity (hasOpacity says whether it did). Returns false with a
 * one-line reason in failure, leaving the functions in an unspecified state.
 */
bool vtkVarianceOcclusionReadViewerColorMap(const std::string& fileName,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, bool& hasOpacity,
  std::string& name, std::string& failure);

#endif
