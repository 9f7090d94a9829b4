//VTK::VarianceOcclusion::Impl
    // Variance occlusion isosurface: find the first crossing of any
    // isovalue between two samples and stop the ray; the crossing is
    // refined and shaded after the loop (vo_finish), once per ray: shading
    // inside the loop would run for every sample at which any ray of a SIMD
    // group or warp hits.
    if (!g_skip)
    {
      float vo_value = vo_scalar(g_dataPos);
      if (vo_hasPrevious && vo_value != vo_previousValue)
      {
        int vo_hit = -1;
        float vo_nearest = 1e30;
        for (int i = 0; i < vo_numberOfIsovalues; ++i)
        {
          float iso = vo_isovalues[i];
          // Several crossed in one step: the one nearest the previous value comes first.
          if ((vo_previousValue - iso) * (vo_value - iso) <= 0.0 &&
            abs(iso - vo_previousValue) < vo_nearest)
          {
            vo_hit = i;
            vo_nearest = abs(iso - vo_previousValue);
          }
        }
        if (vo_hit >= 0)
        {
          vo_hitIsovalue = vo_isovalues[vo_hit];
          vo_hitPosition = g_dataPos;
          vo_hitFound = true;
          g_exit = true;
        }
      }
      if (!vo_hitFound)
      {
        vo_previousValue = vo_value;
        vo_previousPosition = g_dataPos;
        vo_hasPrevious = true;
      }
    }
    else
    {
      vo_hasPrevious = false;
    }
