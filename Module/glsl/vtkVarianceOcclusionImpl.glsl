// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Impl
    // Variance occlusion isosurface, with VTK's own crossing rule: the
    // interval of isovalues the first sample lies in is tracked, and a
    // sample that leaves it crosses one isovalue. The crossing is shaded and
    // composited front to back (vo_crossing).
    if (!g_skip)
    {
      float vo_value = vo_crossingValue(g_dataPos);
      if (g_currentT == 0 && !vo_previousSampled)
      {
        vo_interval = vo_findInterval(vo_value);
      }
      else
      {
        int vo_crossed = -1;
        bool vo_downward = false;
        vo_interval = clamp(vo_interval, 0, vo_numberOfIsovalues);
        if (vo_value < vo_isoBound(vo_interval))
        {
          vo_crossed = vo_interval - 1;
          vo_downward = true;
          --vo_interval;
        }
        if (vo_value > vo_isoBound(vo_interval + 1))
        {
          vo_crossed = vo_interval;
          vo_downward = false;
          ++vo_interval;
        }
        if (vo_crossed >= 0)
        {
          vo_crossing(vo_crossed, vo_downward);
        }
      }
      vo_previousPosition = g_dataPos;
      vo_previousSampled = true;
    }
    else
    {
      vo_previousSampled = false;
    }
