#!/usr/bin/python3
"""Independent computation of the golden values in tests/estimation/noise_test.cpp.

Re-implements, from the published definitions, splitmix64 (Steele et al. 2014), mt19937_64
(Matsumoto & Nishimura; C++ [rand.predef]) and the uniform / Box-Muller transforms documented in
src/estimation/noise.h. Run: /usr/bin/python3 tools/noise_golden.py
"""
import math

M64 = (1 << 64) - 1
GAMMA = 0x9E3779B97F4A7C15


def splitmix_mix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def derive_seed(base, index):
    return splitmix_mix((base + (index + 1) * GAMMA) & M64)


class MT19937_64:
    n, m = 312, 156
    a = 0xB5026F5AA96619E9
    upper, lower = 0xFFFFFFFF80000000, 0x7FFFFFFF

    def __init__(self, seed):
        self.mt = [seed & M64]
        for i in range(1, self.n):
            prev = self.mt[-1]
            self.mt.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & M64)
        self.i = self.n

    def next(self):
        if self.i >= self.n:
            for k in range(self.n):
                x = (self.mt[k] & self.upper) | (self.mt[(k + 1) % self.n] & self.lower)
                xa = x >> 1
                if x & 1:
                    xa ^= self.a
                self.mt[k] = self.mt[(k + self.m) % self.n] ^ xa
            self.i = 0
        y = self.mt[self.i]
        self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & M64


def uniform(raw):
    return ((raw >> 12) + 0.5) * 2.0 ** -52


def main():
    # Standard check of the engine: the 10000th output for the default seed 5489.
    e = MT19937_64(5489)
    for _ in range(9999):
        e.next()
    assert e.next() == 9981545732273789042
    print("derive_seed(42, 0..2):", [hex(derive_seed(42, i)) for i in range(3)])
    seed = derive_seed(42, 0)
    e = MT19937_64(seed)
    raws = [e.next() for _ in range(4)]
    print("raw:", [hex(r) for r in raws])
    print("uniform:", [repr(uniform(r)) for r in raws])
    e = MT19937_64(seed)
    out = []
    for _ in range(3):
        u1, u2 = uniform(e.next()), uniform(e.next())
        r = math.sqrt(-2.0 * math.log(u1))
        out += [r * math.cos(2 * math.pi * u2), r * math.sin(2 * math.pi * u2)]
    print("gauss:", [repr(v) for v in out])
    print("uniform(2^64-1) < 1:", uniform(M64) < 1.0)


if __name__ == "__main__":
    main()
