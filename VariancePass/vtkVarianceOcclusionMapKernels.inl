// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The inner loops of vtkVarianceOcclusionMap: one pass of the pyramid over a
// z-range of output slices, and the scalar range. Not a header of its own:
// vtkVarianceOcclusionMap.cxx includes it twice, once inside namespace
// `baseline` and once inside `avx2` under a target pragma, and picks one at
// run time. Everything here must therefore be self-contained, with internal
// linkage, and use only PassContext, PassState, HalvingTaps and HalvedSize
// from the including file.
//
// The loops are plain and unit-stride over rows of floats so that the
// compiler vectorises them; small fixed trip counts are template arguments.

/// out = sum_t w[t] * rows[t], over n floats. Fused for the common tap counts
/// so that each output is loaded and stored once.
static void CombineRows(
  float* __restrict out, const float* const* rows, const float* w, int taps, int n)
{
  switch (taps)
  {
    case 1:
    {
      const float* __restrict a = rows[0];
      const float w0 = w[0];
      for (int i = 0; i < n; ++i)
      {
        out[i] = w0 * a[i];
      }
      return;
    }
    case 2:
    {
      const float* __restrict a = rows[0];
      const float* __restrict b = rows[1];
      const float w0 = w[0], w1 = w[1];
      for (int i = 0; i < n; ++i)
      {
        out[i] = w0 * a[i] + w1 * b[i];
      }
      return;
    }
    case 3:
    {
      const float* __restrict a = rows[0];
      const float* __restrict b = rows[1];
      const float* __restrict c = rows[2];
      const float w0 = w[0], w1 = w[1], w2 = w[2];
      for (int i = 0; i < n; ++i)
      {
        out[i] = w0 * a[i] + w1 * b[i] + w2 * c[i];
      }
      return;
    }
    case 5:
    {
      const float* __restrict a = rows[0];
      const float* __restrict b = rows[1];
      const float* __restrict c = rows[2];
      const float* __restrict d = rows[3];
      const float* __restrict e = rows[4];
      const float w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3], w4 = w[4];
      for (int i = 0; i < n; ++i)
      {
        out[i] = w0 * a[i] + w1 * b[i] + w2 * c[i] + w3 * d[i] + w4 * e[i];
      }
      return;
    }
    default:
    {
      // Any other length (anisotropic spacing): fused triples, accumulated.
      int t = 0;
      {
        const float* __restrict a = rows[0];
        const float w0 = w[0];
        for (int i = 0; i < n; ++i)
        {
          out[i] = w0 * a[i];
        }
        t = 1;
      }
      for (; t + 2 < taps; t += 3)
      {
        const float* __restrict a = rows[t];
        const float* __restrict b = rows[t + 1];
        const float* __restrict c = rows[t + 2];
        const float w0 = w[t], w1 = w[t + 1], w2 = w[t + 2];
        for (int i = 0; i < n; ++i)
        {
          out[i] += w0 * a[i] + w1 * b[i] + w2 * c[i];
        }
      }
      for (; t < taps; ++t)
      {
        const float* __restrict a = rows[t];
        const float w0 = w[t];
        for (int i = 0; i < n; ++i)
        {
          out[i] += w0 * a[i];
        }
      }
    }
  }
}

/// Halving prefilter [1 2 1]/4 along x of one planar row of n samples.
static void HalveRowX(const float* __restrict in, int n, float* __restrict out)
{
  const int no = HalvedSize(n);
  if (n == 1)
  {
    out[0] = in[0];
    return;
  }
  out[0] = 0.75f * in[0] + 0.25f * in[1];
  int o = 1;
  for (; o < no - 1; ++o)
  {
    out[o] = 0.25f * in[2 * o - 1] + 0.5f * in[2 * o] + 0.25f * in[2 * o + 1];
  }
  if (o < no)
  {
    const int c = 2 * o;
    out[o] = 0.25f * in[c - 1] + 0.5f * in[c] + 0.25f * (c + 1 < n ? in[c + 1] : in[c]);
  }
}

/// The same for a row of C interleaved channels; the output is planar.
template <int C>
static void HalveRowXInterleaved(const float* __restrict in, int n, float* __restrict out)
{
  const int no = HalvedSize(n);
  for (int c = 0; c < C; ++c)
  {
    float* __restrict o_ = out + static_cast<size_t>(c) * no;
    const float* __restrict v = in + c;
    if (n == 1)
    {
      o_[0] = v[0];
      continue;
    }
    o_[0] = 0.75f * v[0] + 0.25f * v[C];
    int o = 1;
    for (; o < no - 1; ++o)
    {
      o_[o] = 0.25f * v[(2 * o - 1) * C] + 0.5f * v[2 * o * C] + 0.25f * v[(2 * o + 1) * C];
    }
    if (o < no)
    {
      const int m = 2 * o;
      o_[o] =
        0.25f * v[(m - 1) * C] + 0.5f * v[m * C] + 0.25f * (m + 1 < n ? v[(m + 1) * C] : v[m * C]);
    }
  }
}

/// Gaussian along x of one planar row, edges repeated; pad holds n + taps - 1.
static void BlurRowX(const float* __restrict in, int n, const float* w, int taps,
  float* __restrict pad, const float** rows, float* __restrict out)
{
  const int r = taps / 2;
  for (int i = 0; i < r; ++i)
  {
    pad[i] = in[0];
    pad[r + n + i] = in[n - 1];
  }
  for (int i = 0; i < n; ++i)
  {
    pad[r + i] = in[i];
  }
  for (int t = 0; t < taps; ++t)
  {
    rows[t] = pad + t;
  }
  CombineRows(out, rows, w, taps, n);
}

/// out = sum_t w[t] * rows[t] for planar rows [C][n], written as n
/// interleaved C-tuples: the z blur and the store in one pass.
template <int C, int Taps>
static void CombineRowsInterleavedFixed(
  float* __restrict out, const float* const* rows, const float* w, int n)
{
  const float* __restrict r[Taps];
  float k[Taps];
  for (int t = 0; t < Taps; ++t)
  {
    r[t] = rows[t];
    k[t] = w[t];
  }
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < C; ++c)
    {
      const size_t at = static_cast<size_t>(c) * n + i;
      float sum = k[0] * r[0][at];
      for (int t = 1; t < Taps; ++t)
      {
        sum += k[t] * r[t][at];
      }
      out[i * C + c] = sum;
    }
  }
}

/// Planar row [C][n] into n interleaved C-tuples.
template <int C>
static void Interleave(const float* __restrict in, int n, float* __restrict out)
{
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < C; ++c)
    {
      out[i * C + c] = in[static_cast<size_t>(c) * n + i];
    }
  }
}

/// One scalar normalised: (v - shift) * scale in [0, 1]. Small integers stay
/// in float, where v - shift is exact; the scale is rounded down so that the
/// largest value gives at most 1, which keeps the loop free of comparisons
/// (a clamp would need -fno-trapping-math to vectorise).
template <typename T>
struct Normaliser
{
  float Shift, Scale;
  Normaliser(double shift, double scale)
    : Shift(static_cast<float>(shift))
    , Scale(static_cast<float>(scale))
  {
    const float span = scale > 0.0 ? static_cast<float>(1.0 / scale) : 0.0f;
    while (span * this->Scale > 1.0f)
    {
      this->Scale = std::nextafter(this->Scale, 0.0f);
    }
  }
  float operator()(T v) const { return (static_cast<float>(v) - this->Shift) * this->Scale; }
};

/// The same in double precision for wide types; NaN and -Inf give 0, +Inf 1.
/// The tests come first: an ordered comparison with NaN would raise the
/// invalid-operation exception that VTK's test drivers trap.
template <typename T>
struct WideNormaliser
{
  double Shift, Scale;
  WideNormaliser(double shift, double scale)
    : Shift(shift)
    , Scale(scale)
  {
  }
  float operator()(T v) const
  {
    const double value = static_cast<double>(v);
    if (!std::isfinite(value))
    {
      return std::isinf(value) && value > 0.0 ? 1.0f : 0.0f;
    }
    const double x = (value - this->Shift) * this->Scale;
    return static_cast<float>(std::min(1.0, std::max(0.0, x)));
  }
};

/// Planar moments [C][n] of the weighted sum of up to three rows of scalars,
/// normalised on the fly: sum_t w[t] * x_t^(m+1) for m < C.
template <typename T, int C, int Taps, bool Contiguous>
static void ScalarMoments(const T* const* rows, int stride, const float* w, int n, double shift,
  double scale, float* __restrict out)
{
  using N = typename std::conditional<std::is_integral<T>::value && sizeof(T) <= 2, Normaliser<T>,
    WideNormaliser<T>>::type;
  const N normalise(shift, scale);
  const T* __restrict r0 = rows[0];
  const T* __restrict r1 = rows[Taps > 1 ? 1 : 0];
  const T* __restrict r2 = rows[Taps > 2 ? 2 : 0];
  const float w0 = w[0], w1 = Taps > 1 ? w[1] : 0.0f, w2 = Taps > 2 ? w[2] : 0.0f;
  float* __restrict o1 = out;
  float* __restrict o2 = out + n;
  float* __restrict o3 = out + (C > 2 ? 2 * n : 0);
  float* __restrict o4 = out + (C > 2 ? 3 * n : 0);
  // Written out (no loop over the powers): the vectoriser needs a flat body.
  for (int i = 0; i < n; ++i)
  {
    const vtkIdType at = Contiguous ? i : static_cast<vtkIdType>(i) * stride;
    const float a = normalise(r0[at]);
    const float b = Taps > 1 ? normalise(r1[at]) : 0.0f;
    const float c = Taps > 2 ? normalise(r2[at]) : 0.0f;
    const float a2 = a * a, b2 = b * b, c2 = c * c;
    float s1 = w0 * a, s2 = w0 * a2;
    if (Taps > 1)
    {
      s1 += w1 * b;
      s2 += w1 * b2;
    }
    if (Taps > 2)
    {
      s1 += w2 * c;
      s2 += w2 * c2;
    }
    o1[i] = s1;
    o2[i] = s2;
    if (C > 2)
    {
      float s3 = w0 * a2 * a, s4 = w0 * a2 * a2;
      if (Taps > 1)
      {
        s3 += w1 * b2 * b;
        s4 += w1 * b2 * b2;
      }
      if (Taps > 2)
      {
        s3 += w2 * c2 * c;
        s4 += w2 * c2 * c2;
      }
      o3[i] = s3;
      o4[i] = s4;
    }
  }
}

/// Typed entry point behind a RowLoader: rows start at the given tuples.
template <typename T, int C>
static void LoadMoments(const void* data, const vtkIdType* starts, const float* w, int taps,
  int stride, int component, int n, double shift, double scale, float* out)
{
  const T* rows[3];
  for (int t = 0; t < taps; ++t)
  {
    rows[t] = static_cast<const T*>(data) + starts[t] * stride + component;
  }
  if (stride == 1)
  {
    switch (taps)
    {
      case 1:
        ScalarMoments<T, C, 1, true>(rows, 1, w, n, shift, scale, out);
        return;
      case 2:
        ScalarMoments<T, C, 2, true>(rows, 1, w, n, shift, scale, out);
        return;
      default:
        ScalarMoments<T, C, 3, true>(rows, 1, w, n, shift, scale, out);
        return;
    }
  }
  switch (taps)
  {
    case 1:
      ScalarMoments<T, C, 1, false>(rows, stride, w, n, shift, scale, out);
      return;
    case 2:
      ScalarMoments<T, C, 2, false>(rows, stride, w, n, shift, scale, out);
      return;
    default:
      ScalarMoments<T, C, 3, false>(rows, stride, w, n, shift, scale, out);
      return;
  }
}

template <typename T>
static RowLoader RowLoaderOf(int moments)
{
  return moments == 2 ? &LoadMoments<T, 2> : &LoadMoments<T, 4>;
}

static RowLoader GetRowLoader(int dataType, int moments)
{
  switch (dataType)
  {
    vtkTemplateMacro(return RowLoaderOf<VTK_TT>(moments));
  }
  return nullptr;
}

/// Output slices [k0, k1) of one pass; see PassContext. Intermediate rows
/// and slices live in per-thread rings, tagged with what they hold, so that a
/// thread that gets the next chunk reuses its halo instead of recomputing it.
template <int C>
static void RunPassChunk(const PassContext& ctx, PassState& state, vtkIdType k0, vtkIdType k1)
{
  const int nxo = ctx.OutDims[0], nyo = ctx.OutDims[1], nzo = ctx.OutDims[2];
  const int nxi = ctx.InDims[0], nyi = ctx.InDims[1], nzi = ctx.InDims[2];
  const int tx = ctx.Taps[0], ty = ctx.Taps[1], tz = ctx.Taps[2];
  const int ry = ty / 2, rz = tz / 2;
  const size_t rowLen = static_cast<size_t>(C) * nxo;
  const size_t planeLen = rowLen * nyo;
  const size_t inRowLen = static_cast<size_t>(C) * nxi;

  // Layout of the per-thread buffer.
  const size_t sizes[] = {
    planeLen * tz,                 // B: xy-blurred slices, ring over z
    rowLen * ty,                   // X: x-blurred rows, ring over y
    inRowLen * 3,                  // Z: z-halved input rows, ring over y
    inRowLen,                      // the y-halved row
    rowLen,                        // the halved (unblurred) row
    static_cast<size_t>(nxo + tx), // x padding
    rowLen                         // the z-blurred row before interleaving
  };
  size_t total = 0;
  for (size_t s : sizes)
  {
    total += s;
  }
  if (state.Buffer.size() < total)
  {
    state.Buffer.resize(total);
  }
  if (state.Pass != ctx.Pass)
  {
    // New data: nothing cached is valid.
    state.Pass = ctx.Pass;
    state.SliceTags.assign(tz, -1);
    state.RowTags.assign(ty, -1);
    state.InputTags.assign(3, -1);
  }
  float* ringB = state.Buffer.data();
  float* ringX = ringB + sizes[0];
  float* ringZ = ringX + sizes[1];
  float* halvedY = ringZ + sizes[2];
  float* halved = halvedY + sizes[3];
  float* pad = halved + sizes[4];
  float* blurredZ = pad + sizes[5];
  // Row pointers for the x, y and z taps.
  std::vector<const float*> pointers(static_cast<size_t>(tx) + ty + 2 * tz);

  // Input row y of output slice b, halved along z (layout of the source:
  // planar moments for scalars, interleaved for a level).
  auto inputRow = [&](int b, int y) -> const float*
  {
    float* slot = ringZ + (y % 3) * inRowLen;
    const long long tag = static_cast<long long>(b) * nyi + y;
    if (state.InputTags[y % 3] == tag)
    {
      return slot;
    }
    Weighted taps[3];
    const int count = ctx.Halve ? HalvingTaps(b, nzi, taps) : 1;
    if (!ctx.Halve)
    {
      taps[0] = { b, 1.0f };
    }
    float weights[3];
    const float* rows[3];
    vtkIdType starts[3];
    for (int t = 0; t < count; ++t)
    {
      weights[t] = taps[t].Weight;
      const vtkIdType index = static_cast<vtkIdType>(taps[t].Index) * nyi + y;
      rows[t] = ctx.Level ? ctx.Level + index * inRowLen : nullptr;
      starts[t] = index * nxi;
    }
    if (ctx.Level)
    {
      CombineRows(slot, rows, weights, count, static_cast<int>(inRowLen));
    }
    else
    {
      ctx.Loader(ctx.Scalars, starts, weights, count, ctx.Components, ctx.Component, nxi, ctx.Shift,
        ctx.Scale, slot);
    }
    state.InputTags[y % 3] = tag;
    return slot;
  };

  // Row j of slice b before the blur, planar [C][nxo].
  auto halvedRow = [&](int b, int j)
  {
    if (!ctx.Halve) // only scalars are used at full resolution: planar already
    {
      const float* row = inputRow(b, j);
      std::copy_n(row, rowLen, halved);
      return;
    }
    Weighted taps[3];
    const int count = HalvingTaps(j, nyi, taps);
    const float* rows[3];
    float weights[3];
    for (int t = 0; t < count; ++t)
    {
      rows[t] = inputRow(b, taps[t].Index);
      weights[t] = taps[t].Weight;
    }
    CombineRows(halvedY, rows, weights, count, static_cast<int>(inRowLen));
    if (ctx.Level)
    {
      HalveRowXInterleaved<C>(halvedY, nxi, halved);
    }
    else
    {
      for (int c = 0; c < C; ++c)
      {
        HalveRowX(
          halvedY + static_cast<size_t>(c) * nxi, nxi, halved + static_cast<size_t>(c) * nxo);
      }
    }
  };

  auto blurredRow = [&](int b, int j) -> const float*
  {
    float* slot = ringX + (j % ty) * rowLen;
    const long long tag = static_cast<long long>(b) * nyo + j;
    if (state.RowTags[j % ty] != tag)
    {
      halvedRow(b, j);
      for (int c = 0; c < C; ++c)
      {
        BlurRowX(halved + static_cast<size_t>(c) * nxo, nxo, ctx.Kernels[0], tx, pad,
          pointers.data(), slot + static_cast<size_t>(c) * nxo);
      }
      state.RowTags[j % ty] = tag;
    }
    return slot;
  };

  auto blurredSlice = [&](int b) -> const float*
  {
    float* slot = ringB + (b % tz) * planeLen;
    if (state.SliceTags[b % tz] != b)
    {
      const float** rows = pointers.data() + tx;
      for (int j = 0; j < nyo; ++j)
      {
        // Rows in increasing order so that each is made once per slice.
        for (int t = 0; t < ty; ++t)
        {
          rows[t] = blurredRow(b, std::min(nyo - 1, std::max(0, j + t - ry)));
        }
        CombineRows(slot + j * rowLen, rows, ctx.Kernels[1], ty, static_cast<int>(rowLen));
      }
      state.SliceTags[b % tz] = b;
    }
    return slot;
  };

  for (vtkIdType k = k0; k < k1; ++k)
  {
    if (ctx.Abort->load(std::memory_order_relaxed))
    {
      return;
    }
    const float** slices = pointers.data() + tx + ty;
    const float** rows = slices + tz;
    for (int t = 0; t < tz; ++t)
    {
      slices[t] = blurredSlice(
        static_cast<int>(std::min<vtkIdType>(nzo - 1, std::max<vtkIdType>(0, k + t - rz))));
    }
    for (int j = 0; j < nyo; ++j)
    {
      for (int t = 0; t < tz; ++t)
      {
        rows[t] = slices[t] + j * rowLen;
      }
      const size_t offset = (static_cast<size_t>(k) * nyo + j) * rowLen;
      if (ctx.OutFloat && !ctx.OutHalf && tz == 5)
      {
        CombineRowsInterleavedFixed<C, 5>(ctx.OutFloat + offset, rows, ctx.Kernels[2], nxo);
        continue;
      }
      CombineRows(blurredZ, rows, ctx.Kernels[2], tz, static_cast<int>(rowLen));
      if (ctx.OutFloat)
      {
        Interleave<C>(blurredZ, nxo, ctx.OutFloat + offset);
      }
      if (ctx.OutHalf)
      {
        unsigned short* out = ctx.OutHalf + offset;
        for (int i = 0; i < nxo; ++i)
        {
          for (int c = 0; c < C; ++c)
          {
            out[i * C + c] = glm::packHalf1x16(blurredZ[static_cast<size_t>(c) * nxo + i]);
          }
        }
      }
    }
    ctx.SliceDone();
  }
}

static void RunPass(const PassContext& ctx, PassState& state, vtkIdType k0, vtkIdType k1)
{
  if (ctx.Moments == 2)
  {
    RunPassChunk<2>(ctx, state, k0, k1);
  }
  else
  {
    RunPassChunk<4>(ctx, state, k0, k1);
  }
}

/// Finite min and max of one component over tuples [begin, end), and the
/// count of non-finite values.
template <typename T>
static void FiniteRangeOf(const void* data, int stride, vtkIdType begin, vtkIdType end,
  double range[2], vtkIdType& nonFinite)
{
  const T* __restrict in = static_cast<const T*>(data);
  if (std::is_integral<T>::value)
  {
    T low = std::numeric_limits<T>::max(), high = std::numeric_limits<T>::lowest();
    if (stride == 1)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        low = std::min(low, in[i]);
        high = std::max(high, in[i]);
      }
    }
    else
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        low = std::min(low, in[i * stride]);
        high = std::max(high, in[i * stride]);
      }
    }
    range[0] = std::min(range[0], static_cast<double>(low));
    range[1] = std::max(range[1], static_cast<double>(high));
  }
  else
  {
    double low = range[0], high = range[1];
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double v = static_cast<double>(in[i * stride]);
      if (std::isfinite(v))
      {
        low = std::min(low, v);
        high = std::max(high, v);
      }
      else
      {
        ++nonFinite;
      }
    }
    range[0] = low;
    range[1] = high;
  }
}

static RangeFunction GetRangeFunction(int dataType)
{
  switch (dataType)
  {
    vtkTemplateMacro(return &FiniteRangeOf<VTK_TT>);
  }
  return nullptr;
}
