// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The foot CT through TestVarianceOcclusionMapperComposite's code: skin
// (30-60) translucent around bone (90-150). A correct picture: the four
// views of that test, the foot from above with the toes at the left, its
// skin drawn as a dense translucent shell; with occlusion the gaps between
// the toes and the folds of the skin darken, and the occlusion-only view is
// white on the open skin and grey between the toes.

#include <string>

int vtkVarianceOcclusionRunCompositeScan(const std::string& scan, int argc, char* argv[]);

int TestVarianceOcclusionMapperCompositeFoot(int argc, char* argv[])
{
  return vtkVarianceOcclusionRunCompositeScan("foot", argc, argv);
}
