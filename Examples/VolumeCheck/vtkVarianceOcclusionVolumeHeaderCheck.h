// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVarianceOcclusionVolumeHeaderCheck.h
 * @brief  Checks a volume file's header before a VTK reader allocates for it.
 *
 * VTK's MetaImage and NRRD readers trust their headers: NDims = 4 overflows
 * a heap buffer, random bytes abort, DimSize 1e5^3 or a negative size throws
 * bad_alloc, a truncated file is read as uninitialised memory, and a file
 * that declares 5 GB with 32 KB of data allocates all 5 GB. The programs
 * check the header first: its text, the dimensions, the components, the
 * element type, the voxels' bytes against the memory budget, and the data
 * the file (or the file it names) actually holds.
 *
 * Used by vtkVarianceOcclusionViewer and by the input fuzz driver.
 */
#ifndef vtkVarianceOcclusionVolumeHeaderCheck_h
#define vtkVarianceOcclusionVolumeHeaderCheck_h

#include <string>

/**
 * Checks the header of a MetaImage (.mha, .mhd) or NRRD (.nrrd, .nhdr)
 * file; other files pass unchecked. Returns an empty string when the file
 * may be given to VTK's reader, or one line saying why not. memoryBudget is
 * the most bytes the voxels may take.
 */
std::string vtkVarianceOcclusionCheckVolumeHeader(const std::string& path, double memoryBudget);

#endif
