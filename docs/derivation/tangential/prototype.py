"""Independent prototype of the no-slip tangential contact problem (paper section 3) for a
layer (mu1, nu1, thickness H) bonded to a substrate (mu0, nu0) or to a rigid base.

Derivation: DERIVATION.md beside this file.  Run:  python3 prototype.py  [--quick]
(numpy + scipy; single-threaded on purpose.)

Unknowns (dimensionless, sigma = s/a in [0, 1], lambda = a/H):
    H0[q0](k) = int_0^a chi(t) cos(k t) dt - eps int_0^a psi(t) qf(k t) dt,   eps = nu1/(2 - nu1)
    H2[q2](k) = int_0^a psi(t) qf(k t) dt,      qf(x) = sin(x)/x - cos(x)
    chi(a sigma) = (4 mu1 Delta / pi) X(sigma),  psi(a sigma) = (4 mu1 Delta / pi) Y(sigma)
Equations on 0 < sigma < 1:
    (2-nu) X + lam int_0^1 [kXX X + kXY Y] dtau = 1
    4(1-nu)/(2-nu) Y - nu X + (nu/sigma) int_0^sigma X + lam int_0^1 [kYX X + kYY Y] dtau = 0
Compliance C_x mu1 a = 2 Delta mu1 a / P_x = 1 / (4 int_0^1 X).
"""
import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import sys
import numpy as np
from numpy.polynomial.legendre import leggauss, legvander
from scipy.interpolate import CubicSpline
from scipy import integrate, special

PI = np.pi


# ----------------------------------------------------------------------------------------------
# layered-body response functions (closed forms of src/kernels, as given in the brief)
# ----------------------------------------------------------------------------------------------
class Body:
    """Gamma = mu1/mu0 (0 = rigid base), nu1, nu0."""

    def __init__(self, gam, nu1, nu0=0.3):
        self.gam, self.nu1 = gam, nu1
        self.nu0 = nu0 if gam > 0 else 0.0
        k1 = 3 - 4 * nu1
        k0 = 3 - 4 * self.nu0 if gam > 0 else 0.0
        self.l = (gam * k0 - k1) / (1 + gam * k0)
        self.m = (gam - 1) / (gam + k1)
        self.g = (gam - 1) / (gam + 1)

    def KL(self, b):
        l, m = self.l, self.m
        e2 = np.exp(-2 * b)
        d = 1 - (l + m + 4 * m * b * b) * e2 + l * m * e2 * e2
        return e2 * (l + m - 4 * m * b * (1 - b) - 2 * l * m * e2) / d

    def KT(self, b):
        e2 = np.exp(-2 * b)
        return 2 * self.g * e2 / (1 - self.g * e2)

    # the combinations entering the equations (eps = nu/(2-nu))
    def combos(self):
        nu = self.nu1
        c = 2 * (1 - nu) / (2 - nu)
        return {
            "A": lambda b: (1 - nu) * self.KL(b) + self.KT(b),        # (M+N)/2
            "B": lambda b: (1 - nu) * self.KL(b) - self.KT(b),        # (M-N)/2
            "eA+B": lambda b: c * (self.KL(b) - self.KT(b)),          # [M-(1-nu)N]/(2-nu)
            "A+eB": lambda b: c * (self.KL(b) + self.KT(b)),          # [M+(1-nu)N]/(2-nu)
        }


# ----------------------------------------------------------------------------------------------
# independent check of K_L, K_T: transfer-matrix (Stroh-type) solution of the plane-strain and
# antiplane Fourier-mode problems, no closed forms involved
# ----------------------------------------------------------------------------------------------
def system_matrix(k, mu, nu):
    """d/dz y = M y for y = [Ux, Uz, Sxz, Szz], fields ~ exp(i k x), z into the body."""
    lam = 2 * mu * nu / (1 - 2 * nu)
    M = np.zeros((4, 4), complex)
    # Ux' = Sxz/mu - i k Uz
    M[0, 1] = -1j * k
    M[0, 2] = 1 / mu
    # Uz' = (Szz - i k lam Ux)/(lam + 2 mu)
    M[1, 0] = -1j * k * lam / (lam + 2 * mu)
    M[1, 3] = 1 / (lam + 2 * mu)
    # Sxz' = -i k Sxx,  Sxx = (lam+2mu) i k Ux + lam Uz'
    M[2, 0] = k * k * (lam + 2 * mu) - k * k * lam * lam / (lam + 2 * mu)
    M[2, 3] = -1j * k * lam / (lam + 2 * mu)
    # Szz' = -i k Sxz
    M[3, 2] = -1j * k
    return M


def KL_transfer(body, beta):
    from scipy.linalg import expm, null_space

    mu1, nu1 = 1.0, body.nu1
    M1 = system_matrix(beta, mu1, nu1)          # H = 1, k = beta
    P = expm(M1 * 1.0)                          # y(H) = P y(0)
    if body.gam == 0:
        # y(H): Ux = Uz = 0
        cond = P[:2, :]
    else:
        mu0 = mu1 / body.gam
        M0 = system_matrix(beta, mu0, body.nu0)
        Ns = null_space((M0 + beta * np.eye(4)) @ (M0 + beta * np.eye(4)))   # decaying modes
        # y(H) must lie in span(Ns): its component orthogonal to Ns vanishes
        Q = null_space(Ns.conj().T).conj().T
        cond = Q @ P
    # unknown y(0) = [Ux, Uz, Sxz=-1, Szz=0]  (unit shear traction on the body)
    y0_known = np.array([0, 0, -1.0, 0], complex)
    Amat = cond[:, :2]
    rhs = -cond[:, 2:] @ y0_known[2:]
    Ux, Uz = np.linalg.solve(Amat, rhs)
    return (beta * Ux / (1 - nu1)).real - 1.0


def KT_transfer(body, beta):
    # W'' = k^2 W; state [W, mu W']; traction on the body -mu W'(0) = 1
    c, s = np.cosh(beta), np.sinh(beta)
    P = np.array([[c, s / beta], [beta * s, c]])       # mu1 = 1
    # y(0) = [W0, -1]; y(1) = P y(0); substrate: mu0 W' = -beta mu0 W  -> S = -beta W / gam
    # i.e. gam*S + beta*W = 0 at z = H (gam = 0: W = 0)
    r = np.array([beta, body.gam])
    W0 = (r @ P[:, 1]) / (r @ P[:, 0])
    return beta * W0 - 1.0


# ----------------------------------------------------------------------------------------------
# quadrature helpers
# ----------------------------------------------------------------------------------------------
def composite_gauss(breaks, npts):
    x, w = leggauss(npts)
    xs, ws = [], []
    for a, b in zip(breaks[:-1], breaks[1:]):
        xs.append(0.5 * (b - a) * x + 0.5 * (b + a))
        ws.append(0.5 * (b - a) * w)
    return np.concatenate(xs), np.concatenate(ws)


def beta_rule(x_max, beta_max=26.0, npts=20):
    h = min(0.5, 3.0 / max(x_max, 1e-9))
    breaks = [0.0, 1 / 64, 1 / 16, 1 / 8, 1 / 4, 1 / 2, 1.0]
    n = int(np.ceil((beta_max - 1.0) / h))
    breaks += list(1.0 + (beta_max - 1.0) * np.arange(1, n + 1) / n)
    return composite_gauss(np.array(breaks), npts)


def transforms(K, x, chunk=4000):
    """F(x) = int K cos(bx), F1 = int K sin(bx)/b, F2 = int K (1-cos bx)/b^2 by direct
    beta quadrature (vectorised over x)."""
    x = np.asarray(x, float)
    xm = np.max(np.abs(x)) if x.size else 1.0
    b, w = beta_rule(xm)
    wk = w * K(b)
    F = np.empty_like(x)
    F1 = np.empty_like(x)
    F2 = np.empty_like(x)
    flat = x.ravel()
    for i in range(0, flat.size, chunk):
        xx = flat[i:i + chunk, None] * b[None, :]
        F.ravel()[i:i + chunk] = np.cos(xx) @ wk
        F1.ravel()[i:i + chunk] = np.sin(xx) @ (wk / b)
        F2.ravel()[i:i + chunk] = (2 * np.sin(0.5 * xx) ** 2) @ (wk / b ** 2)
    return F, F1, F2


class Transform:
    """F, F1, F2 of one kernel K, either exact per call ('direct') or cubic splines of the
    direct values on a uniform grid of step h ('spline', for large lambda)."""

    def __init__(self, K, x_max, mode="direct", h=0.01):
        self.K, self.mode = K, mode
        if mode == "spline":
            xs = np.linspace(0, x_max * 1.0001 + 4 * h, int(np.ceil(x_max / h)) + 5)
            F, F1, F2 = transforms(K, xs)
            # F, F2 even, F1 odd: clamped/natural ends are irrelevant far from 0 if we mirror
            xx = np.concatenate([-xs[:0:-1], xs])
            self.s = [CubicSpline(xx, np.concatenate([F[:0:-1], F])),
                      CubicSpline(xx, np.concatenate([-F1[:0:-1], F1])),
                      CubicSpline(xx, np.concatenate([F2[:0:-1], F2]))]

    def __call__(self, x):
        if self.mode == "direct":
            return transforms(self.K, x)
        return tuple(s(x) for s in self.s)


# ----------------------------------------------------------------------------------------------
# the three reduced kernels, in terms of p = lambda*sigma, q = lambda*tau
# ----------------------------------------------------------------------------------------------
def kern_cc(T, p, q):
    """int K cos(bp) cos(bq) db = [F(p-q) + F(p+q)]/2"""
    Fp, _, _ = T(p + q)
    Fm, _, _ = T(p - q)
    return 0.5 * (Fp + Fm)


def kern_cq(T, p, q):
    """int K cos(bp) qf(bq) db = [F1(p+q) - F1(p-q)]/(2q) - [F(p+q) + F(p-q)]/2"""
    Fp, F1p, _ = T(p + q)
    Fm, F1m, _ = T(p - q)
    return (F1p - F1m) / (2 * q) - 0.5 * (Fp + Fm)


def kern_qq(T, p, q):
    """int K qf(bp) qf(bq) db = [G(p+q) - G(p-q)]/(2pq) + [F(p+q) + F(p-q)]/2,
    G(x) = F2(x) - x F1(x) = -int_0^x y F(y) dy"""
    Fp, F1p, F2p = T(p + q)
    Fm, F1m, F2m = T(p - q)
    Gp = F2p - (p + q) * F1p
    Gm = F2m - (p - q) * F1m
    return (Gp - Gm) / (2 * p * q) + 0.5 * (Fp + Fm)


def qf(x):
    x = np.asarray(x, float)
    out = np.empty_like(x)
    small = np.abs(x) < 1e-2
    xs = x[small]
    out[small] = xs ** 2 / 3 - xs ** 4 / 30 + xs ** 6 / 840
    xl = x[~small]
    out[~small] = np.sin(xl) / xl - np.cos(xl)
    return out


def brute(K, fa, fb, p, q):
    """direct beta quadrature of int K fa(bp) fb(bq) db (for checking only)."""
    b, w = beta_rule(max(np.max(p), np.max(q)) * 2)
    wk = w * K(b)
    out = np.empty(np.broadcast(p, q).shape)
    P, Q = np.broadcast_arrays(p, q)
    for idx in np.ndindex(out.shape):
        out[idx] = np.sum(wk * fa(b * P[idx]) * fb(b * Q[idx]))
    return out



def reduced_kernels(body, lam, s, mode="direct"):
    """the four kernels from the cosine transforms of K_L and K_T only (everything is linear
    in K): F, F1, F2 are evaluated once at x = lambda(sigma + tau) and lambda(sigma - tau)."""
    nu = body.nu1
    n = len(s)
    xmax = 2 * lam
    TL = Transform(body.KL, xmax, mode)
    TT = Transform(body.KT, xmax, mode)
    p = lam * s[:, None] * np.ones((1, n))     # lambda sigma (row index i)
    q = lam * s[None, :] * np.ones((n, 1))     # lambda tau (column index j)
    FLp, FLm = TL(p + q), TL(p - q)
    FTp, FTm = TT(p + q), TT(p - q)

    def comb(cl, ct):
        mk = lambda a, b: tuple(cl * u + ct * v for u, v in zip(a, b))
        return mk(FLp, FTp), mk(FLm, FTm)

    def cc(P, M):
        return 0.5 * (P[0] + M[0])

    def cq(P, M, pp, qq):          # cos(b pp) qf(b qq); P, M at pp+qq, pp-qq
        return (P[1] - M[1]) / (2 * qq) - 0.5 * (P[0] + M[0])

    def qq_(P, M, pp, qq):
        Gp = P[2] - (pp + qq) * P[1]
        Gm = M[2] - (pp - qq) * M[1]
        return (Gp - Gm) / (2 * pp * qq) + 0.5 * (P[0] + M[0])

    c = 2 * (1 - nu) / (2 - nu)
    A = comb(1 - nu, 1.0)
    B = comb(1 - nu, -1.0)
    AB = comb(c, -c)        # eps A + B = c (K_L - K_T)
    BA = comb(c, c)         # A + eps B = c (K_L + K_T)
    kXX = (2 / PI) * cc(*A)
    kXY = -(2 / PI) * cq(*AB, p, q)
    # qf(sigma) cos(tau): pp = q (tau), qq = p (sigma); F at q+p (same) and q-p (F, F2 even, F1 odd)
    Bp, Bm = B
    Bm_swapped = (Bm[0], -Bm[1], Bm[2])
    kYX = -(2 / PI) * cq(Bp, Bm_swapped, q, p)
    kYY = (2 / PI) * qq_(*BA, p, q)
    return kXX, kXY, kYX, kYY

# ----------------------------------------------------------------------------------------------
# Nystrom solver
# ----------------------------------------------------------------------------------------------
def volterra_matrix(x, wx):
    """V[i, j]: (1/sigma_i) int_0^sigma_i l_j(tau) dtau for the Lagrange basis l_j on the
    Gauss-Legendre nodes tau_j = (1 + x_j)/2 (via the Legendre series)."""
    n = len(x)
    Pn = legvander(x, n)                               # P_0..P_n at nodes
    # interpolation: f(x) = sum_k c_k P_k(x), c_k = (2k+1)/2 sum_j w_j P_k(x_j) f_j (k < n)
    C = (np.arange(n)[:, None] * 2 + 1) / 2 * (Pn[:, :n].T * wx[None, :])
    # int_{-1}^{y} P_k = (P_{k+1}(y) - P_{k-1}(y))/(2k+1) (k >= 1), y + 1 (k = 0)
    Ik = np.empty((n, n))
    Ik[:, 0] = x + 1
    for k in range(1, n):
        Ik[:, k] = (Pn[:, k + 1] - Pn[:, k - 1]) / (2 * k + 1)
    sig = (1 + x) / 2
    return (0.5 * Ik @ C) / sig[:, None]


def solve(body, lam, n=48, mode="direct", kernels=None, return_all=False):
    nu = body.nu1
    x, wx = leggauss(n)
    s = (1 + x) / 2
    w = wx / 2
    if lam == 0:
        kXX = kXY = kYX = kYY = np.zeros((n, n))
    elif kernels is not None:
        kXX, kXY, kYX, kYY = kernels(body, lam, s)
    else:
        kXX, kXY, kYX, kYY = reduced_kernels(body, lam, s, mode)
    V = volterra_matrix(x, wx)
    I = np.eye(n)
    Amat = np.block([
        [(2 - nu) * I + lam * kXX * w, lam * kXY * w],
        [-nu * I + nu * V + lam * kYX * w, 4 * (1 - nu) / (2 - nu) * I + lam * kYY * w],
    ])
    rhs = np.concatenate([np.ones(n), np.zeros(n)])
    sol = np.linalg.solve(Amat, rhs)
    X, Y = sol[:n], sol[n:]
    C = 1 / (4 * np.dot(w, X))
    if return_all:
        return C, s, w, X, Y
    return C


def brute_kernels(body, lam, s):
    """the four kernels by direct beta quadrature of the products (check only)."""
    cb = body.combos()
    P = lam * s[:, None] * np.ones((1, len(s)))
    Q = P.T
    kXX = (2 / PI) * brute(cb["A"], np.cos, np.cos, P, Q)
    kXY = -(2 / PI) * brute(cb["eA+B"], np.cos, qf, P, Q)
    kYX = -(2 / PI) * brute(cb["B"], qf, np.cos, P, Q)
    kYY = (2 / PI) * brute(cb["A+eB"], qf, qf, P, Q)
    return kXX, kXY, kYX, kYY


# ----------------------------------------------------------------------------------------------
# surface tractions (Copson / Westmann inversions), normalised by P_x/(pi a^2)
# ----------------------------------------------------------------------------------------------
def legendre_fit(s, X):
    """Legendre series of the nodal values (on [0,1]) -> callable f and f'."""
    from numpy.polynomial import Legendre
    n = len(s)
    x = 2 * s - 1
    _, wx = leggauss(n)
    V = legvander(x, n - 1)
    c = ((2 * np.arange(n) + 1) / 2) * (V.T @ (wx * X))
    f = Legendre(c, domain=[0, 1])
    return f, f.deriv()


def tractions(body, s, w, X, Y, rho):
    """q0/(P/(pi a^2)) and q2/(P/(pi a^2)) at rho < 1 (regular parts + edge coefficients)."""
    nu = body.nu1
    eps = nu / (2 - nu)
    fX, dX = legendre_fit(s, X)
    fY, dY = legendre_fit(s, Y)
    fZ, dZ = legendre_fit(s, Y / s ** 2)      # Y/sigma^2 (regular, even)
    scale = 1 / (2 * np.dot(w, X))           # (4 mu Delta/(pi a)) / (P/(pi a^2))
    out0, out2 = [], []
    u, wu = leggauss(60)
    u = (1 + u) / 2
    wu = wu / 2
    for r in np.atleast_1d(rho):
        # int_r^1 f(t) dt / sqrt(t^2 - r^2): t = sqrt(r^2 + (1-r^2) v^2)... use t = r cosh-free
        # substitution t^2 = r^2 + (1 - r^2) u^2 -> dt/sqrt(t^2-r^2) = sqrt(1-r^2) du / t
        t = np.sqrt(r * r + (1 - r * r) * u * u)
        jac = np.sqrt(1 - r * r) / t
        I1 = np.sum(wu * jac * (dX(t) + eps * (fY(t) / t + dY(t))))
        I2 = np.sum(wu * jac * dZ(t))
        edge0 = (fX(1.0) + eps * fY(1.0)) / np.sqrt(1 - r * r)
        edge2 = fY(1.0) / np.sqrt(1 - r * r)
        out0.append(scale * (edge0 - I1))
        out2.append(scale * r * r * (edge2 - I2))
    return np.array(out0), np.array(out2), scale * (fX(1.0) + eps * fY(1.0)), scale * fY(1.0)


# ----------------------------------------------------------------------------------------------
# checks
# ----------------------------------------------------------------------------------------------
def check_kernels():
    print("== 0. response functions: closed forms vs transfer-matrix solution")
    worst = 0.0
    for body in (Body(0.0, 0.3), Body(2.0, 0.3, 0.28), Body(0.33, 0.33, 0.28), Body(1.0, 0.28, 0.28),
                 Body(1.0, 0.2, 0.4), Body(10.0, 0.25, 0.35)):
        for b in (0.05, 0.3, 1.0, 2.5, 6.0):
            worst = max(worst, abs(KL_transfer(body, b) - body.KL(b)),
                        abs(KT_transfer(body, b) - body.KT(b)))
    print(f"   max |K_L - K_L,transfer|, |K_T - K_T,transfer| over 6 pairs x 5 beta: {worst:.2e}")
    b = Body(2.0, 0.3, 0.28)
    print(f"   beta->0: 1+K_L(0) = {1 + b.KL(1e-9):.6f}  Gamma(1-nu0)/(1-nu1) = {2 * 0.72 / 0.7:.6f};"
          f"  1+K_T(0) = {1 + b.KT(1e-9):.6f}  Gamma = 2")


def check_abel():
    print("== 1. Abel-type operators (numerical quadrature)")
    k, s = 2.3, 0.7
    # O0: (2/pi) d/ds int_0^s r J0(kr)/sqrt(s^2-r^2) dr = (2/pi) cos(ks)
    f0 = lambda ss: integrate.quad(lambda th: ss * np.sin(th) * special.j0(k * ss * np.sin(th)), 0, PI / 2,
                                   epsabs=1e-14, epsrel=1e-14)[0]
    # O2: s^-2 d/ds int_0^s r^3 J2(kr)/sqrt(s^2-r^2) dr = qf(ks)
    f2 = lambda ss: integrate.quad(lambda th: (ss * np.sin(th)) ** 3 * special.jv(2, k * ss * np.sin(th)),
                                   0, PI / 2, epsabs=1e-14, epsrel=1e-14)[0]
    h = 1e-4
    d0 = (f0(s + h) - f0(s - h)) / (2 * h)
    d2 = (f2(s + h) - f2(s - h)) / (2 * h) / s ** 2
    print(f"   d/ds int r J0/sqrt = {d0:.10f}   cos(ks) = {np.cos(k * s):.10f}")
    print(f"   s^-2 d/ds int r^3 J2/sqrt = {d2:.10f}   qf(ks) = {qf(np.array([k * s]))[0]:.10f}")
    # the order-2 Copson representation: H2[q2] for q2 = r^2 p(r), p from chi~ = psi/t^2
    # test psi(t) = t^2 (1 - t^2) on a = 1: H2[q2](k) must equal int_0^1 psi(t) qf(kt) dt
    psi = lambda t: t ** 2 * (1 - t ** 2)
    # chi~ = 1 - t^2, p(r) = chi~(1)/sqrt(1-r^2) - int_r^1 chi~'/sqrt = int_r^1 2t/sqrt(t^2-r^2) = 2 sqrt(1-r^2)
    q2 = lambda r: r ** 2 * 2 * np.sqrt(1 - r * r)
    for kk in (0.7, 3.1):
        lhs = integrate.quad(lambda r: q2(r) * special.jv(2, kk * r) * r, 0, 1, epsabs=1e-13)[0]
        rhs = integrate.quad(lambda t: psi(t) * qf(np.array([kk * t]))[0], 0, 1, epsabs=1e-13)[0]
        print(f"   k={kk}: H2[r^2 p](k) = {lhs:.12f}   int psi qf(kt) dt = {rhs:.12f}")


def check_reduction():
    print("== 2. reduction of the beta integrals to F, F1, F2 (random points, direct quadrature)")
    rng = np.random.default_rng(1)
    worst = 0.0
    for body in (Body(0.0, 0.3), Body(2.0, 0.3, 0.28)):
        K = body.combos()["A"]
        T = Transform(K, 12.0)
        p = rng.uniform(0.001, 5, 12)
        q = rng.uniform(0.001, 5, 12)
        for fa, fb, fn in ((np.cos, np.cos, kern_cc), (np.cos, qf, kern_cq), (qf, qf, kern_qq)):
            ref = brute(K, fa, fb, p, q)
            red = fn(T, p, q)
            worst = max(worst, np.max(np.abs(ref - red)))
    print(f"   max |direct - reduced| (cos.cos, cos.qf, qf.qf; 2 bodies x 12 points): {worst:.2e}")


def main(quick=False):
    check_kernels()
    check_abel()
    check_reduction()

    print("== 3. Nystrom solution vs brute-force kernels (n = 20, lambda = 1, Case 4)")
    b4 = Body(2.0, 0.3, 0.28)
    c_red = solve(b4, 1.0, n=20)
    c_bru = solve(b4, 1.0, n=20, kernels=brute_kernels)
    print(f"   C_x mu1 a: reduced kernels {c_red:.10f}, brute-force kernels {c_bru:.10f}")

    print("== 4a. homogeneous / lambda = 0: Mindlin (2 - nu1)/4")
    for nu in (0.3, 0.28, 0.33):
        C0 = solve(Body(0.0, nu), 0.0, n=16)
        C1 = solve(Body(1.0, nu, nu), 2.0, n=40)           # Gamma = 1, nu0 = nu1: K = 0
        print(f"   nu = {nu}: lambda=0 {C0:.6f}; Gamma=1,nu0=nu1, lambda=2: {C1:.6f}; (2-nu)/4 = {(2 - nu) / 4:.6f}")
    Cm, s, w, X, Y = solve(Body(0.0, 0.3), 0.0, n=16, return_all=True)
    q0, q2, e0, e2 = tractions(Body(0.0, 0.3), s, w, X, Y, np.array([0.0, 0.5, 0.9]))
    print(f"   Mindlin tractions at rho = 0, .5, .9: q0/(P/pi a^2) = {np.round(q0, 6)} "
          f"(exact {np.round(0.5 / np.sqrt(1 - np.array([0, .25, .81])), 6)}), q2 = {np.round(q2, 6)}")

    print("== 4b. Table 3, C_x mu1 a = 2 Delta mu1 a / P_x")
    cases = {
        "Case 1 (G=0, nu1=.3)": Body(0.0, 0.3),
        "Case 2 (G=.33, nu1=.33, nu0=.28)": Body(0.33, 0.33, 0.28),
        "Case 3 (G=1, nu1=nu0=.28)": Body(1.0, 0.28, 0.28),
        "Case 4 (G=2, nu1=.3, nu0=.28)": Body(2.0, 0.3, 0.28),
    }
    paper = {
        "Case 1 (G=0, nu1=.3)": [0.425, 0.387, 0.352, 0.321, 0.295, 0.272, 0.194, 0.150, 0.122, 0.104],
        "Case 2 (G=.33, nu1=.33, nu0=.28)": [0.418, 0.397, 0.377, 0.360, 0.345, 0.332, 0.286, 0.258, 0.240, 0.227],
        "Case 3 (G=1, nu1=nu0=.28)": [0.418] * 10,
        "Case 4 (G=2, nu1=.3, nu0=.28)": [0.425, 0.447, 0.468, 0.486, 0.503, 0.518, 0.574, 0.613, 0.640, 0.661],
    }
    lams = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 2.0, 3.0, 4.0, 5.0]
    if quick:
        lams = [0.0, 0.2, 1.0, 2.0, 5.0]
    results = {}
    for name, body in cases.items():
        row = []
        for lam in lams:
            n = 48 if lam <= 5 else int(16 * lam)
            row.append(solve(body, lam, n=n))
        results[name] = row
        print(f"   {name}")
        for lam, c in zip(lams, row):
            ref = paper[name][[0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 2.0, 3.0, 4.0, 5.0].index(lam)]
            print(f"      a/H = {lam:3.1f}: {c:.4f}   (paper {ref:.3f}, diff {c - ref:+.4f})")
    # convergence in n at the hardest entry
    c48 = solve(cases["Case 1 (G=0, nu1=.3)"], 5.0, n=48)
    c80 = solve(cases["Case 1 (G=0, nu1=.3)"], 5.0, n=80)
    print(f"   convergence, Case 1, a/H = 5: n=48 {c48:.10f}  n=80 {c80:.10f}")

    cd = solve(Body(2.0, 0.3, 0.28), 5.0, n=60)
    cs = solve(Body(2.0, 0.3, 0.28), 5.0, n=60, mode="spline")
    print(f"   spline-tabulated transforms (used for a/H > 5) vs direct, Case 4, a/H = 5: {cs:.10f} vs {cd:.10f}")

    print("== 4c. thin layer on a rigid base: C_x mu1 a -> (2/pi)(H/a)")
    b1 = Body(0.0, 0.3)
    lam_list = [5.0, 10.0, 20.0] if quick else [5.0, 10.0, 20.0, 40.0, 80.0]
    for lam in lam_list:
        n = max(48, int(10 * lam))
        c = solve(b1, lam, n=n, mode="spline" if lam > 5 else "direct")
        lim = 2 / (PI * lam)
        print(f"   a/H = {lam:5.1f} (n={n}): C_x mu1 a = {c:.6f}; (2/pi)H/a = {lim:.6f}; ratio {c / lim:.6f};"
              f" lambda (1 - ratio) = {lam * (1 - c / lim):.5f}")

    print("== 4d. Gamma > 0, a/H large: C_x mu1 a -> Gamma (2 - nu0)/4")
    for body in (Body(2.0, 0.3, 0.28), Body(0.33, 0.33, 0.28)):
        lim = body.gam * (2 - body.nu0) / 4
        for lam in lam_list:
            n = max(48, int(10 * lam))
            c = solve(body, lam, n=n, mode="spline" if lam > 5 else "direct")
            print(f"   Gamma={body.gam}: a/H = {lam:5.1f} (n={n}): C_x mu1 a = {c:.6f}; limit {lim:.6f};"
                  f" lambda (1 - C/limit) = {lam * (1 - c / lim):.5f}")

    print("== 5. surface tractions, Case 1 and Case 4 at a/H = 1 (normalised by P_x/(pi a^2))")
    rho = np.array([0.0, 0.3, 0.6, 0.9])
    for name in ("Case 1 (G=0, nu1=.3)", "Case 4 (G=2, nu1=.3, nu0=.28)"):
        body = cases[name]
        C, s, w, X, Y = solve(body, 1.0, n=48, return_all=True)
        q0, q2, e0, e2 = tractions(body, s, w, X, Y, rho)
        print(f"   {name}: edge coefficients q0 ~ {e0:.5f}/sqrt(1-rho^2), q2 ~ {e2:.5f} rho^2/sqrt(1-rho^2)")
        print(f"      rho = {rho}:  q0 = {np.round(q0, 5)}  q2 = {np.round(q2, 5)}")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
