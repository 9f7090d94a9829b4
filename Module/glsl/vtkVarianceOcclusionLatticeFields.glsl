// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::LatticeFields
// What the ray caster's shared steps read of VTK's own shader, declared for
// a pass of vtkVarianceOcclusionLatticePass (vtkVarianceOcclusionShader
// Dialect keeps what they are in VTK): the volume texture and its
// normalisation, bound to a scalars texture of the field; the ray's state,
// unused. Then the voxel of the lattice that the fragment computes.
uniform sampler3D in_volume[1];
uniform vec4 in_volume_scale[1];
uniform vec4 in_volume_bias[1];
uniform vec2 in_scalarsRange[4];
uniform vec3 in_cellStep[1];
uniform vec3 in_cellSpacing[1];
uniform vec3 in_texMin[1];
uniform vec3 in_texMax[1];
uniform mat4 ip_inverseTextureDataAdjusted;
vec3 g_dataPos;
vec3 g_dirStep;
bool g_exit;
float g_terminatePointMax;

// A draw renders slices vo_slice, vo_slice + 1, ... stacked along y, each
// vo_sliceHeight rows high.
uniform int vo_slice;
uniform int vo_sliceHeight;
uniform mat4 vo_latticeToDataset; // lattice voxel index to dataset point

// This fragment's voxel of the lattice.
ivec3 vo_latticeVoxel()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  return ivec3(pixel.x, pixel.y % vo_sliceHeight, vo_slice + pixel.y / vo_sliceHeight);
}

// The dataset point of this fragment's voxel.
vec3 vo_latticePoint()
{
  return (vo_latticeToDataset * vec4(vec3(vo_latticeVoxel()), 1.0)).xyz;
}
