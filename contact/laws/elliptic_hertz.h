// Hertz's force-overlap law for an elliptical contact, as a factor on the
// equivalent-sphere form.
//
// Two surfaces whose gap near the contact is (K_min x^2 + K_max y^2)/2 touch, under
// load, on an ellipse of semi-axes a >= b. Hertz's exact solution (Johnson, Contact
// Mechanics, sections 4.2-4.3) relates the load P to the overlap delta through the
// complete elliptic integrals K(e), E(e) of the eccentricity e = sqrt(1 - k^2), k = b/a:
//   K_max/K_min = (E/k^2 - K)/(K - E)                       (fixes k)
//   a^2 = 2 delta (K - E)/(K_min e^2 K),   P = (2 pi/3) E* a delta / K.
// The usual shortcut replaces the ellipse by a circle of the equivalent radius
// R_e = 1/sqrt(K_min K_max): P_e = (4/3) E* sqrt(R_e) delta^(3/2). The two agree for a
// circular contact and within 1 % up to K_max/K_min = 2 (sphere on cylinder), but the
// shortcut underestimates elongated contacts: x1.11 at ratio 10, x1.44 at 100 (cylinders
// crossing at 11 degrees), x2.99 at 1e4 (1.1 degrees). The factor
//   c(q) = P/P_e = (pi/2) sqrt(2 (K - E)/(e^2 K)) q^(1/4) / K,   q = K_max/K_min >= 1,
// depends on q only; it multiplies the equivalent-sphere force (equivalently,
// R* = c^2 R_e) and leaves P proportional to delta^(3/2).
#pragma once

namespace fiberdem {

/// c(q) >= 1 for the curvature ratio q = K_max/K_min >= 1 (c(1) = 1). Tabulated once per
/// process in ln q (step 1/8, cubic interpolation, relative error < 3e-7) up to
/// q = e^64; held constant beyond (there R_e itself is unbounded).
double elliptic_hertz_factor(double curvature_ratio);

/// The same factor computed directly (root-finding for k, AGM for K and E); slow, for
/// the table and the tests.
double elliptic_hertz_factor_direct(double curvature_ratio);

}  // namespace fiberdem
