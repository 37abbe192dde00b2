// The five-nearest kernel of NearestLanes.cxx, written once for every lane width: that file
// includes it once per instruction set, inside a namespace that defines `Lanes` (the vector
// type V, its mask M, its integer type I, its width and the operations used below) and under
// that instruction set's target pragma. No include guard: it is meant to be included again.

// e^x for x <= 0: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by a degree-7 polynomial of minimal
// relative error, 2^n from the exponent bits; x is clamped at -87 so 2^n stays normal.
inline Lanes::V Exp(Lanes::V x)
{
  using L = Lanes;
  x = L::Max(x, L::Set(ExpLow));
  const L::I n = L::Round(L::Mul(x, L::Set(Log2E)));
  const L::V nf = L::ToFloat(n);
  const L::V r =
    L::Sub(L::Sub(x, L::Mul(nf, L::Set(Ln2High))), L::Mul(nf, L::Set(Ln2Low)));
  L::V p = L::Set(ExpP[0]);
  for (int i = 1; i < 6; ++i)
  {
    p = L::Add(L::Mul(p, r), L::Set(ExpP[i]));
  }
  p = L::Add(L::Add(L::Mul(L::Mul(p, r), r), r), L::Set(1.0f));
  return L::Mul(p, L::TwoTo(n));
}

// FiveNearestBasis (NearestLanes.h) for Lanes::Width pixels.
void Kernel(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean)
{
  using L = Lanes;
  const L::V lane = L::Add(L::Set(first), L::Iota());
  const L::V inf = L::Set(std::numeric_limits<float>::infinity());
  L::V t[5] = { inf, inf, inf, inf, inf };
  L::V k[5] = { L::Set(0.0f), L::Set(0.0f), L::Set(0.0f), L::Set(0.0f), L::Set(0.0f) };
  for (int i = 0; i < nc; ++i)
  {
    const L::V dx = L::Sub(L::Set(ex[i]), lane);
    L::V d = L::Add(L::Mul(dx, dx), L::Set(ey2[i]));
    if (!L::Any(L::Less(d, t[4])))
    {
      continue; // beyond every lane's fifth (the ranks are sorted): no stage would change
    }
    L::V c = L::Set(static_cast<float>(i));
    for (int s = 0; s < 5; ++s)
    {
      // Where d beats rank s it takes that place, and the old one moves on down.
      const L::M m = L::Less(d, t[s]);
      const L::V nt = L::Select(m, d, t[s]), nk = L::Select(m, c, k[s]);
      d = L::Select(m, t[s], d);
      c = L::Select(m, k[s], c);
      t[s] = nt;
      k[s] = nk;
    }
  }
  L::I index[5];
  for (int s = 0; s < 5; ++s)
  {
    index[s] = L::ToIndex(k[s]);
    L::StoreIndex(rank + s * MaxNearestLanes, index[s]);
  }
  const L::V d0 = L::Sqrt(t[0]), scale = L::Set(-invLength);
  L::Store(nearest, d0);
  L::V b[5];
  L::V w = L::Set(1.0f); // the sum of b, rank 0's being exp(0)
  for (int s = 1; s < 5; ++s)
  {
    b[s] = Exp(L::Mul(L::Sub(L::Sqrt(t[s]), d0), scale));
    L::Store(basis + (s - 1) * MaxNearestLanes, b[s]);
    w = L::Add(w, b[s]);
  }
  // Eq. 5: the b-weighted mean of the five candidates' tensors, component by component.
  const L::V inverse = L::Div(L::Set(1.0f), w);
  for (int c = 0; c < 3; ++c)
  {
    const float* row = tensors + static_cast<std::ptrdiff_t>(c) * stride;
    L::V sum = L::Lookup(row, stride, index[0]);
    for (int s = 1; s < 5; ++s)
    {
      sum = L::Add(sum, L::Mul(b[s], L::Lookup(row, stride, index[s])));
    }
    L::Store(mean + c * MaxNearestLanes, L::Mul(sum, inverse));
  }
}
