#!/usr/bin/env python3
"""Searches for exact edge touches that a BVH node test's form misses with a given widening
(isect/box_slab_rcp.hpp; docs/bounds/box.md, "Halved constants: touching rays they miss").

The ray d = (a, b, 0), o = (-a M, -b M, 0) enters the box through x = lo_x = a S at the moment it
leaves through y = hi_y = b S: t* = K = M + S for both. The search takes odd a, b whose
reciprocals round the widening's way back, random M, S, and evaluates the form's operations in
exact rational arithmetic with round-to-nearest-even at T's and W's precision. It prints each
(a, b, M, S) whose computed near end exceeds the computed far end (a miss of an exact hit);
tests/intersect/box_rcp_widening.cpp pins such cases and re-checks them with the real kernels.
Not part of the build; nothing else reads its output.

  scripts/rcp-widening-search.py FORM P_T P_W C_NUM C_LOG2 SEED TRIES
    FORM narrow | folded | widening; P_T, P_W the significand bits of T and W (float input:
    24 53; double input: 53 64); the widening c = C_NUM * 2^-C_LOG2; e.g. the narrow form with
    c = u_f: narrow 24 53 1 24 11 40000.
"""
import random
import sys
from fractions import Fraction as F


def rn(x, p):
    """x rounded to nearest (ties to even) with a p-bit significand (no exponent limits)."""
    if x == 0:
        return F(0)
    s = -1 if x < 0 else 1
    x = abs(x)
    e = x.numerator.bit_length() - x.denominator.bit_length()
    if F(2) ** e > x:
        e -= 1
    if F(2) ** (e + 1) <= x:
        e += 1
    scale = F(2) ** (p - 1 - e)
    m = x * scale
    fl = m.numerator // m.denominator
    r = m - fl
    if r > F(1, 2) or (r == F(1, 2) and fl % 2 == 1):
        fl += 1
    return s * F(fl) / scale


def main():
    form = sys.argv[1]
    pt, pw = int(sys.argv[2]), int(sys.argv[3])
    c = F(sys.argv[4]) / F(2) ** int(sys.argv[5])
    random.seed(int(sys.argv[6]))
    tries = int(sys.argv[7])
    RT = lambda x: rn(x, pt)
    RW = lambda x: rn(x, pw)

    def slab(a_exact, d, s):  # s = -1: a near end, +1: a far end; the form's slab t
        inv = RW(1 / F(d))
        if form == "narrow":
            return RT(RT(a_exact) * RT(RW(inv * (1 + s * c))))
        if form == "folded":
            return RW(RW(a_exact) * RW(inv * (1 + s * c)))
        t = RW(RW(a_exact) * inv)  # widening: c a power of two, |t| c exact
        return RW(t + s * abs(t) * c)

    def rho(a, s):  # how far the reciprocal (and its scaling) rounds, relative
        return (RW(RW(1 / F(a)) * (1 + s * c)) if form != "widening" else RW(1 / F(a))) * a

    odd = list(range(1, 512, 2))
    ups = sorted(odd, key=lambda a: -rho(a, -1))[:16]
    dns = sorted(odd, key=lambda a: rho(a, 1))[:16]
    mbits = pt - 9
    found = 0
    for it in range(tries):
        a, b = random.choice(ups), random.choice(dns)
        if a == b:
            continue
        M = F(random.randrange(2 ** (mbits - 1), 2 ** mbits))
        r = random.randrange(0, pw + 8)
        S = F(random.randrange(2 ** (mbits - 1), 2 ** mbits)) / F(2) ** r
        if random.randrange(2):
            S = -S
        K = M + S
        if K <= 0:
            continue
        if slab(a * K, a, -1) > slab(b * K, b, 1):
            found += 1
            print("FOUND a=%d b=%d M=%s S=%s/2^%d" % (a, b, M, S * F(2) ** r, r))
            if found >= 4:
                break
    print("done", it + 1, "tries,", found, "found")


if __name__ == "__main__":
    main()
