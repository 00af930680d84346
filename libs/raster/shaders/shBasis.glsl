// The real orthonormal SH basis of libs/envmap (SphericalHarmonics.h, evalShBasis) for bands
// l <= kShOrder = LUMO_SH_ORDER (0..8, a #define of the program variant): the same index
// i = l(l+1) + m, no Condon-Shortley phase, band 1 ordered (y, z, x), and the same recurrences.
// With (C_m, S_m) the real and imaginary parts of (x + i y)^m and the normalised
// Q_l^m(z) = sqrt(2 - delta_m0) K_lm P_l^m(z) / sin^m(theta):
//   Q_m^m = sqrt((2 - delta_m0) (2m + 1) / (4 pi)) prod_{k=1..m} sqrt((2k - 1) / (2k)),
//   Q_l^m = sqrt((4l^2 - 1) / (l^2 - m^2)) z Q_{l-1}^m
//         - sqrt((2l + 1) ((l - 1)^2 - m^2) / ((2l - 3) (l^2 - m^2))) Q_{l-2}^m,
// so Y_l0 = Q_l^0, Y_lm = Q_l^m C_m and Y_l-m = Q_l^m S_m. The loops run to compile-time
// bounds, so the compiler unrolls them and folds the constants.
const int kShOrder = LUMO_SH_ORDER;
const int kShCount = (kShOrder + 1) * (kShOrder + 1);

int shIndex(int l, int m) {
    return l * (l + 1) + m;
}

// Y_i(d) for i < kShCount; d of unit length.
void shBasis(vec3 d, out float y[kShCount]) {
    float c = 1.0, s = 0.0;  // C_m, S_m
    float ratio = 1.0;       // prod_{k=1..m} sqrt((2k - 1) / (2k))
    for (int m = 0; m <= kShOrder; ++m) {
        if (m > 0) {
            ratio *= sqrt(float(2 * m - 1) / float(2 * m));
            const float cNext = d.x * c - d.y * s;
            s = d.x * s + d.y * c;
            c = cNext;
        }
        float previous = 0.0;
        float q = sqrt(float((m == 0 ? 1 : 2) * (2 * m + 1)) / (4.0 * 3.14159265358979)) * ratio;
        for (int l = m; l <= kShOrder; ++l) {
            if (l == m + 1) {
                previous = q;
                q *= sqrt(float(4 * l * l - 1) / float(l * l - m * m)) * d.z;
            } else if (l > m + 1) {
                const float lm = float(l * l - m * m);
                const float zFactor = sqrt(float(4 * l * l - 1) / lm);
                const float previousFactor = sqrt(float((2 * l + 1) * ((l - 1) * (l - 1) - m * m)) /
                                                  (float(2 * l - 3) * lm));
                const float next = zFactor * d.z * q - previousFactor * previous;
                previous = q;
                q = next;
            }
            if (m == 0) {
                y[shIndex(l, 0)] = q;
            } else {
                y[shIndex(l, m)] = q * c;
                y[shIndex(l, -m)] = q * s;
            }
        }
    }
}
