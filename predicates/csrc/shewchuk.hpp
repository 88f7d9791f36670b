// Shewchuk's adaptive orient2d and incircle on doubles: the stage-A filter, then exact expansions.
//
// Reference: J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", Discrete & Computational Geometry 18 (1997), and his predicates.c, whose
// names are kept (Two_Sum, Two_Product, Fast_Expansion_Sum_Zeroelim, Scale_Expansion_Zeroelim,
// ccwerrboundA, iccerrboundA, detleft, detright, detsum, permanent) so that each line can be held
// against it.
//
// Deviations from predicates.c:
// * Stages B and C are not ported: when the stage-A filter cannot decide, the determinant is
//   evaluated exactly as an expansion (as orient2dexact / incircleexact do, but from exact
//   differences: Two_Diff of the coordinates, then products of expansions). Undecided cases are
//   rare on real input, and one exact stage is much less code to hold against the paper.
// * Shewchuk's bounds and expansions assume that no operation overflows or underflows. Every
//   function here is therefore called only on coordinates in the *safe domain*: each coordinate
//   is 0 or has magnitude in [2^-200, 2^200] (`in_safe_domain`). Proof that nothing underflows or
//   overflows there: such a coordinate is a multiple of 2^-252 (its ulp is at least
//   2^(-200-52)), so is every difference of two of them and both parts of its Two_Diff; a product
//   of k such parts is a multiple of 2^(-252 k), so for k <= 4 (incircle's degree) every nonzero
//   product and every product's roundoff term is at least 2^-1008 > 2^-1022, a normal double.
//   Magnitudes stay below 2^(4 * 201 + 4) < 2^1023. Hence every Two_Sum / Two_Product is exact
//   and the stage-A error bounds hold as proved in the paper. Callers check the domain once, at
//   the boundary, and take the exact path (Python integers or rationals) outside it.
// * Compile with -ffp-contract=off: a fused multiply-add would break Two_Product's error term.
//
// Sign conventions: orient2d > 0 when a, b, c turn counter-clockwise (y up); incircle > 0 when d
// lies strictly inside the circle through a, b, c given counter-clockwise (sign reversed if
// a, b, c are clockwise). Both return -1, 0 or +1.
#ifndef EARCLIP_SHEWCHUK_HPP
#define EARCLIP_SHEWCHUK_HPP

#include <cmath>

namespace shewchuk {

constexpr double epsilon = 1.1102230246251565e-16;  // 2^-53
constexpr double splitter = 134217729.0;            // 2^27 + 1
constexpr double ccwerrboundA = (3.0 + 16.0 * epsilon) * epsilon;
constexpr double iccerrboundA = (10.0 + 96.0 * epsilon) * epsilon;
constexpr double safe_lo = 6.223015277861142e-61;   // 2^-200
constexpr double safe_hi = 1.6069380442589903e+60;  // 2^200

// True when v is 0 or 2^-200 <= |v| <= 2^200 (NaN and infinities are outside).
inline bool in_safe_domain(double v) {
    double m = std::fabs(v);
    return v == 0.0 || (m >= safe_lo && m <= safe_hi);
}

inline void Fast_Two_Sum(double a, double b, double& x, double& y) {
    x = a + b;
    double bvirt = x - a;
    y = b - bvirt;
}

inline void Two_Sum(double a, double b, double& x, double& y) {
    x = a + b;
    double bvirt = x - a;
    double avirt = x - bvirt;
    double bround = b - bvirt;
    double around = a - avirt;
    y = around + bround;
}

inline void Two_Diff(double a, double b, double& x, double& y) {
    x = a - b;
    double bvirt = a - x;
    double avirt = x + bvirt;
    double bround = bvirt - b;
    double around = a - avirt;
    y = around + bround;
}

inline void Split(double a, double& ahi, double& alo) {
    double c = splitter * a;
    double abig = c - a;
    ahi = c - abig;
    alo = a - ahi;
}

inline void Two_Product(double a, double b, double& x, double& y) {
    x = a * b;
    double ahi, alo, bhi, blo;
    Split(a, ahi, alo);
    Split(b, bhi, blo);
    double err1 = x - (ahi * bhi);
    double err2 = err1 - (alo * bhi);
    double err3 = err2 - (ahi * blo);
    y = (alo * blo) - err3;
}

// h = e + f for nonoverlapping expansions sorted by increasing magnitude; zero components
// dropped. h must have room for elen + flen components. Returns the length of h.
inline int Fast_Expansion_Sum_Zeroelim(int elen, const double* e, int flen, const double* f,
                                       double* h) {
    if (elen == 0) {
        for (int i = 0; i < flen; ++i) h[i] = f[i];
        return flen;
    }
    if (flen == 0) {
        for (int i = 0; i < elen; ++i) h[i] = e[i];
        return elen;
    }
    double Q, Qnew, hh;
    double enow = e[0];
    double fnow = f[0];
    int eindex = 0, findex = 0, hindex = 0;
    if ((fnow > enow) == (fnow > -enow)) {
        Q = enow;
        enow = (++eindex < elen) ? e[eindex] : 0.0;
    } else {
        Q = fnow;
        fnow = (++findex < flen) ? f[findex] : 0.0;
    }
    if ((eindex < elen) && (findex < flen)) {
        if ((fnow > enow) == (fnow > -enow)) {
            Fast_Two_Sum(enow, Q, Qnew, hh);
            enow = (++eindex < elen) ? e[eindex] : 0.0;
        } else {
            Fast_Two_Sum(fnow, Q, Qnew, hh);
            fnow = (++findex < flen) ? f[findex] : 0.0;
        }
        Q = Qnew;
        if (hh != 0.0) h[hindex++] = hh;
        while ((eindex < elen) && (findex < flen)) {
            if ((fnow > enow) == (fnow > -enow)) {
                Two_Sum(Q, enow, Qnew, hh);
                enow = (++eindex < elen) ? e[eindex] : 0.0;
            } else {
                Two_Sum(Q, fnow, Qnew, hh);
                fnow = (++findex < flen) ? f[findex] : 0.0;
            }
            Q = Qnew;
            if (hh != 0.0) h[hindex++] = hh;
        }
    }
    while (eindex < elen) {
        Two_Sum(Q, enow, Qnew, hh);
        enow = (++eindex < elen) ? e[eindex] : 0.0;
        Q = Qnew;
        if (hh != 0.0) h[hindex++] = hh;
    }
    while (findex < flen) {
        Two_Sum(Q, fnow, Qnew, hh);
        fnow = (++findex < flen) ? f[findex] : 0.0;
        Q = Qnew;
        if (hh != 0.0) h[hindex++] = hh;
    }
    if ((Q != 0.0) || (hindex == 0)) h[hindex++] = Q;
    return hindex;
}

// h = e * b; zero components dropped. h must have room for 2 * elen components.
inline int Scale_Expansion_Zeroelim(int elen, const double* e, double b, double* h) {
    double Q, sum, hh, product1, product0;
    int hindex = 0;
    Two_Product(e[0], b, Q, hh);
    if (hh != 0.0) h[hindex++] = hh;
    for (int eindex = 1; eindex < elen; ++eindex) {
        Two_Product(e[eindex], b, product1, product0);
        Two_Sum(Q, product0, sum, hh);
        if (hh != 0.0) h[hindex++] = hh;
        Fast_Two_Sum(product1, sum, Q, hh);
        if (hh != 0.0) h[hindex++] = hh;
    }
    if ((Q != 0.0) || (hindex == 0)) h[hindex++] = Q;
    return hindex;
}

// Sign of an expansion: that of its largest (last) component; Zeroelim keeps it nonzero unless
// the whole expansion is zero.
inline int sign_of(int len, const double* e) {
    double top = e[len - 1];
    return (top > 0.0) - (top < 0.0);
}

// h = e * f (products of expansions), by scaling e by each component of f and summing.
// h needs 2 * elen * flen components; scratch needs 2 * elen + 2 * elen * flen.
inline int Expansion_Product(int elen, const double* e, int flen, const double* f, double* h,
                             double* scratch) {
    double* term = scratch;
    double* acc = scratch + 2 * elen;
    int hlen = 0;
    for (int i = 0; i < flen; ++i) {
        int tlen = Scale_Expansion_Zeroelim(elen, e, f[i], term);
        int alen = Fast_Expansion_Sum_Zeroelim(hlen, h, tlen, term, acc);
        for (int k = 0; k < alen; ++k) h[k] = acc[k];
        hlen = alen;
    }
    return hlen;
}

// Exact sign of (ax - cx)(by - cy) - (ay - cy)(bx - cx), all coordinates in the safe domain.
inline int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy) {
    double acx[2], bcy[2], acy[2], bcx[2];
    Two_Diff(ax, cx, acx[1], acx[0]);
    Two_Diff(by, cy, bcy[1], bcy[0]);
    Two_Diff(ay, cy, acy[1], acy[0]);
    Two_Diff(bx, cx, bcx[1], bcx[0]);
    double left[8], right[8], scratch[4 + 8], det[16];
    // Two_Diff gives (x, y) with y the smaller part: as an expansion, [y, x].
    double e1[2] = {acx[0], acx[1]}, f1[2] = {bcy[0], bcy[1]};
    double e2[2] = {acy[0], acy[1]}, f2[2] = {-bcx[0], -bcx[1]};
    int llen = Expansion_Product(2, e1, 2, f1, left, scratch);
    int rlen = Expansion_Product(2, e2, 2, f2, right, scratch);
    int dlen = Fast_Expansion_Sum_Zeroelim(llen, left, rlen, right, det);
    return sign_of(dlen, det);
}

// orient2d with Shewchuk's stage-A filter; coordinates in the safe domain.
inline int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
    double detleft = (ax - cx) * (by - cy);
    double detright = (ay - cy) * (bx - cx);
    double det = detleft - detright;
    double detsum;
    if (detleft > 0.0) {
        if (detright <= 0.0) return (det > 0.0) - (det < 0.0);
        detsum = detleft + detright;
    } else if (detleft < 0.0) {
        if (detright >= 0.0) return (det > 0.0) - (det < 0.0);
        detsum = -detleft - detright;
    } else {
        return (det > 0.0) - (det < 0.0);
    }
    double errbound = ccwerrboundA * detsum;
    if (det >= errbound || -det >= errbound) return (det > 0.0) - (det < 0.0);
    // Stage B of orient2dadapt when the differences are exact (their Two_Diff tails are zero,
    // as for collinear points on a grid, where stage A can never decide a zero): the
    // determinant is then acx * bcy - acy * bcx exactly, one Two_Two_Diff of two Two_Products.
    double acx, acxtail, bcx, bcxtail, acy, acytail, bcy, bcytail;
    Two_Diff(ax, cx, acx, acxtail);
    Two_Diff(bx, cx, bcx, bcxtail);
    Two_Diff(ay, cy, acy, acytail);
    Two_Diff(by, cy, bcy, bcytail);
    if (acxtail == 0.0 && acytail == 0.0 && bcxtail == 0.0 && bcytail == 0.0) {
        double l1, l0, r1, r0;
        Two_Product(acx, bcy, l1, l0);
        Two_Product(acy, bcx, r1, r0);
        double e[2] = {l0, l1}, f[2] = {-r0, -r1}, h[4];
        int hlen = Fast_Expansion_Sum_Zeroelim(2, e, 2, f, h);
        return sign_of(hlen, h);
    }
    return orient2d_exact(ax, ay, bx, by, cx, cy);
}

// Exact incircle sign, all coordinates in the safe domain.
inline int incircle_exact(double ax, double ay, double bx, double by, double cx, double cy,
                          double dx, double dy) {
    double adx[2], ady[2], bdx[2], bdy[2], cdx[2], cdy[2];
    // Two_Diff gives (hi, lo); store expansions as [lo, hi].
    Two_Diff(ax, dx, adx[1], adx[0]);
    Two_Diff(ay, dy, ady[1], ady[0]);
    Two_Diff(bx, dx, bdx[1], bdx[0]);
    Two_Diff(by, dy, bdy[1], bdy[0]);
    Two_Diff(cx, dx, cdx[1], cdx[0]);
    Two_Diff(cy, dy, cdy[1], cdy[0]);
    double scratch[2 * 16 + 2 * 16 * 16];
    double t1[8], t2[8], lift[16], cross[16], term[512];
    double acc1[1024], acc2[1536];
    int acclen = 0;
    double* acc = acc1;
    double* next = acc2;
    // det = alift * (bdx cdy - cdx bdy) + blift * (cdx ady - adx cdy) + clift * (adx bdy - bdx ady)
    const double* P[3][2] = {{adx, ady}, {bdx, bdy}, {cdx, cdy}};
    for (int r = 0; r < 3; ++r) {
        const double* px = P[r][0];
        const double* py = P[r][1];
        const double* qx = P[(r + 1) % 3][0];
        const double* qy = P[(r + 1) % 3][1];
        const double* sx = P[(r + 2) % 3][0];
        const double* sy = P[(r + 2) % 3][1];
        int l1 = Expansion_Product(2, px, 2, px, t1, scratch);
        int l2 = Expansion_Product(2, py, 2, py, t2, scratch);
        int llen = Fast_Expansion_Sum_Zeroelim(l1, t1, l2, t2, lift);
        double nsx[2] = {-sx[0], -sx[1]};
        int c1 = Expansion_Product(2, qx, 2, sy, t1, scratch);
        int c2 = Expansion_Product(2, nsx, 2, qy, t2, scratch);
        int clen = Fast_Expansion_Sum_Zeroelim(c1, t1, c2, t2, cross);
        int tlen = Expansion_Product(llen, lift, clen, cross, term, scratch);
        int nlen = Fast_Expansion_Sum_Zeroelim(acclen, acc, tlen, term, next);
        double* swap = acc;
        acc = next;
        next = swap;
        acclen = nlen;
    }
    return sign_of(acclen, acc);
}

// incircle with Shewchuk's stage-A filter; coordinates in the safe domain.
inline int incircle(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                    double dy) {
    double adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
    double ady = ay - dy, bdy = by - dy, cdy = cy - dy;
    double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    double alift = adx * adx + ady * ady;
    double cdxady = cdx * ady, adxcdy = adx * cdy;
    double blift = bdx * bdx + bdy * bdy;
    double adxbdy = adx * bdy, bdxady = bdx * ady;
    double clift = cdx * cdx + cdy * cdy;
    double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                       (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                       (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
    double errbound = iccerrboundA * permanent;
    if (det > errbound || -det > errbound) return (det > 0.0) - (det < 0.0);
    return incircle_exact(ax, ay, bx, by, cx, cy, dx, dy);
}

}  // namespace shewchuk

#endif
