// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec

// vtkVarianceOcclusionAmbientVolume's GPU build: each fragment is a voxel
// of the map's level 0 lattice (vo_latticeVoxel), and gets
// the occlusion a composite sample there would estimate
// (vtkVarianceOcclusionComposite.glsl), with the ray caster's own shared
// steps, which vtkVarianceOcclusionLatticePass inserts at the tag.

//VTK::Output::Dec

// vtkOpenGLQuadHelper's vertex shader feeds texCoord and fails when the
// fragment shader lets it be optimised out; the voxel comes from gl_FragCoord.
in vec2 texCoord;

//VO::SharedSteps

void main()
{
  if (any(lessThan(texCoord, vec2(0.0))))
  {
    discard; // never: the quad's coordinates are in [0, 1]
  }
  vec3 p = vo_latticePoint();
  vec3 texturePosition = vo_texturePosition(p);
  float value = vo_scalar(texturePosition);
  float thresholdValue =
    vo_compositeThresholdMode == VO_COMPOSITE_THRESHOLD_SAMPLE_VALUE ? value : vo_compositeThreshold;
  float t = (thresholdValue - vo_mapNormalization.x) * vo_mapNormalization.y;
  vec3 n = vo_neighbourhoodNormal(p, vec3(0.0));
  float occlusion = 0.0;
  if (n == vec3(0.0))
  {
    // No surface here: the whole sphere, as two hemispheres about the
    // index z axis, with no tangent plane (one far below each).
    vec3 up = vo_indexToDataset * vec3(0.0, 0.0, 1.0);
    occlusion = vo_sampling == VO_SAMPLING_CONES
      ? 0.5 * (vo_coneOcclusion(p, up, t, 1e30) + vo_coneOcclusion(p, -up, t, 1e30))
      : 0.5 * (vo_normalOcclusion(p, up, t) + vo_normalOcclusion(p, -up, t));
  }
  else if (vo_sampling == VO_SAMPLING_CONES)
  {
    // The opacity map's tangent half-space holds the voxel's own material.
    vo_planeFill = vo_opacityMap == 1 ? vo_transferFunction(value).a : 1.0;
    occlusion = vo_coneOcclusion(p, n, t, 0.0);
  }
  else
  {
    occlusion = vo_normalOcclusion(p, n, t);
  }
  gl_FragData[0] = vec4(occlusion);
}
