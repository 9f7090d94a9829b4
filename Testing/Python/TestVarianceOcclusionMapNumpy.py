# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkVarianceOcclusionMap from Python, checked against numpy.

Builds maps from a numpy array and from vtkRTAnalyticSource and compares
levels with a numpy evaluation of the same definition: normalise by the
finite range, take the moments x and x^2, halve with [1 2 1]/4 keeping every
second sample (edges repeated), blur with the map's own separable kernels
(edges repeated). Exits 0 on success, 1 on failure.
"""

import sys

import numpy as np

import vtkvarianceocclusion
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy


def halve(volume, axis):
    """[1 2 1]/4 at every second sample along axis, edges repeated."""
    n = volume.shape[axis]
    padded = np.concatenate(
        [np.take(volume, [0], axis), volume, np.take(volume, [n - 1], axis)], axis)
    count = (n - 1) // 2 + 1
    centre = np.arange(count) * 2 + 1  # in padded indices
    return (0.25 * np.take(padded, centre - 1, axis) + 0.5 * np.take(padded, centre, axis)
            + 0.25 * np.take(padded, centre + 1, axis))


def blur(volume, kernel, axis):
    """Correlation with an odd symmetric kernel along axis, edges repeated."""
    radius = len(kernel) // 2
    n = volume.shape[axis]
    result = np.zeros_like(volume)
    for t, weight in enumerate(kernel):
        index = np.clip(np.arange(n) + t - radius, 0, n - 1)
        result += weight * np.take(volume, index, axis)
    return result


def numpy_levels(values, the_map):
    """The map's levels from numpy, as arrays [z, y, x, moment]."""
    low, high = np.nanmin(values), np.nanmax(values)
    scale = 1.0 / (high - low) if high > low else 1.0
    x = np.clip((values.astype(np.float64) - low) * scale, 0.0, 1.0)
    volume = np.stack([x ** (m + 1) for m in range(the_map.GetNumberOfMoments())], axis=-1)
    for _ in range(the_map.GetStartLevel()):
        for axis in range(3):
            volume = halve(volume, axis)
    levels = []
    for level in range(the_map.GetNumberOfBuiltLevels()):
        if level > 0:
            volume = levels[-1]
            for axis in range(3):
                volume = halve(volume, axis)
        blurred = volume
        for vtk_axis in range(3):
            weights = [0.0] * 64
            count = the_map.GetLevelKernel(level, vtk_axis, weights, 64)
            # numpy axes are z, y, x: VTK's x is numpy axis 2.
            blurred = blur(blurred, np.array(weights[:count]), 2 - vtk_axis)
        levels.append(blurred)
    return levels


def built_level(the_map, level):
    image = the_map.GetLevel(level)
    nx, ny, nz = image.GetDimensions()
    moments = vtk_to_numpy(image.GetPointData().GetArray("Moments"))
    return moments.reshape(nz, ny, nx, -1)


def check(name, values, the_map, tolerance=2e-6):
    expected = numpy_levels(values, the_map)
    worst = 0.0
    for level in range(the_map.GetNumberOfBuiltLevels()):
        got = built_level(the_map, level)
        if got.shape != expected[level].shape:
            print("%s: level %d has shape %s, numpy %s FAILED"
                  % (name, level, got.shape, expected[level].shape))
            return False
        worst = max(worst, float(np.max(np.abs(got - expected[level]))))
    ok = the_map.GetNumberOfBuiltLevels() > 0 and worst <= tolerance
    print("%-46s max |map - numpy| %.3g (tolerance %g) %s"
          % (name, worst, tolerance, "ok" if ok else "FAILED"))
    return ok


def main():
    ok = True

    # From numpy: a uint16 volume, [z, y, x] order, odd and even sizes.
    rng = np.random.default_rng(7)
    z, y, x = np.mgrid[0:21, 0:26, 0:33]
    values = (1000 * (np.hypot(np.hypot(x - 15, y - 11), z - 9) < 8)
              + rng.integers(0, 300, size=x.shape)).astype(np.uint16)
    image = vtkImageData()
    image.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    image.SetSpacing(0.5, 0.5, 0.5)
    scalars = numpy_to_vtk(values.ravel(), deep=True)
    scalars.SetName("values")
    image.GetPointData().SetScalars(scalars)
    the_map = vtkvarianceocclusion.vtkVarianceOcclusionMap()
    the_map.SetInputData(image)
    the_map.Update()
    ok &= check("numpy uint16 33x26x21, half start", values, the_map)

    # One voxel by hand: level 0 at the sphere's centre (level 0 is at half
    # resolution, so voxel (7, 5, 4) of level 0 sits on input (14, 10, 8)).
    level0 = built_level(the_map, 0)
    expected0 = numpy_levels(values, the_map)[0]
    print("level 0 voxel (7, 5, 4): map %.7f %.7f, numpy %.7f %.7f"
          % (level0[4, 5, 7, 0], level0[4, 5, 7, 1], expected0[4, 5, 7, 0], expected0[4, 5, 7, 1]))

    # From vtkRTAnalyticSource, full start and four moments.
    source = vtkRTAnalyticSource()
    source.SetWholeExtent(-12, 12, -10, 10, -8, 8)
    the_map = vtkvarianceocclusion.vtkVarianceOcclusionMap()
    the_map.SetInputConnection(source.GetOutputPort())
    the_map.SetStartLevel(vtkvarianceocclusion.vtkVarianceOcclusionMap.FullResolution)
    the_map.SetNumberOfMoments(4)
    the_map.SetNumberOfLevels(3)
    the_map.Update()
    output = source.GetOutput()
    nx, ny, nz = output.GetDimensions()
    rt = vtk_to_numpy(output.GetPointData().GetScalars()).reshape(nz, ny, nx)
    ok &= check("vtkRTAnalyticSource 25x21x17, full start, 4 moments", rt, the_map)

    # The normalisation and sigma exposed to Python agree with numpy.
    low, high = float(rt.min()), float(rt.max())
    ok &= abs(the_map.GetScalarShift() - low) < 1e-9 * max(1.0, abs(low))
    ok &= abs(the_map.GetScalarScale() * (high - low) - 1.0) < 1e-9
    ok &= abs(the_map.GetLevelSigma(1) - 2.0 * max(output.GetSpacing())) < 1e-12
    print("normalisation and sigma", "ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
