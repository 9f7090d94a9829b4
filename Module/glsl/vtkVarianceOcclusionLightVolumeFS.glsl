// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec

// A texture of vtkVarianceOcclusionLightVolume: each fragment is a voxel
// of a map level's lattice (vo_latticeVoxel), and gets the soft shadow
// (vo_softShadow, section 4.3) of up to four lights (vo_volumeLights, -1
// for none) that a composite sample there would march, with the ray
// caster's own shared steps, which vtkVarianceOcclusionLatticePass inserts
// at the tag. The march starts where a sample's does, one data voxel out
// along the outward normal, here the neighbourhood's
// (vo_neighbourhoodNormal): a voxel at a
// surface marched from itself is shadowed by the surface's own material
// at a grazing light, and the scalars' own normal would make the
// trilinearly read volume as noisy as the scan.

//VTK::Output::Dec

// vtkOpenGLQuadHelper's vertex shader feeds texCoord and fails when the
// fragment shader lets it be optimised out; the voxel comes from gl_FragCoord.
in vec2 texCoord;

//VO::SharedSteps

uniform int vo_volumeLights[4];
// The voxels a drawn sample may read (vtkVarianceOcclusionVisibleLattice);
// the others, mostly air, whose march would cross the whole volume, hold 0.
uniform int vo_masked;
uniform sampler3D vo_latticeMask;

void main()
{
  if (any(lessThan(texCoord, vec2(0.0))))
  {
    discard; // never: the quad's coordinates are in [0, 1]
  }
  if (vo_masked == 1 &&
    texelFetch(vo_latticeMask, vo_latticeVoxel(), 0).r == 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 p = vo_latticePoint();
  float thresholdValue = vo_compositeThresholdMode == VO_COMPOSITE_THRESHOLD_SAMPLE_VALUE
    ? vo_scalar(vo_texturePosition(p))
    : vo_compositeThreshold;
  float t = (thresholdValue - vo_mapNormalization.x) * vo_mapNormalization.y;
  vec3 n = vo_neighbourhoodNormal(p, vec3(0.0));
  vec3 origin = p + n * (2.0 * vo_halfVoxelAlong(n));
  vec4 shadows = vec4(0.0);
  for (int k = 0; k < 4; ++k)
  {
    int light = vo_volumeLights[k];
    if (light >= 0 && light < vo_numberOfLights)
    {
      float reach;
      vec3 toLight = vo_towardLight(light, origin, reach);
      shadows[k] = vo_softShadow(origin, toLight, reach, t);
    }
  }
  gl_FragData[0] = shadows;
}
