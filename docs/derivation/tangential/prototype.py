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

    def KN(self, b):
        """normal-load kernel (src/kernels): mu1 xi u_z = (1-nu1)(1+K_N) p."""
        l, m = self.l, self.m
        e2 = np.exp(-2 * b)
        d = 1 - (l + m + 4 * m * b * b) * e2 + l * m * e2 * e2
        return e2 * (l + m + 4 * m * b * (1 + b) - 2 * l * m * e2) / d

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
    """composite Gauss-Legendre on [0, beta_max]: panels graded towards beta = 0, and no panel
    wider than min(0.5, 3/x_max) (at most ~1/2 period of cos(beta x) per 20-point panel)."""
    h = min(0.5, 3.0 / max(x_max, 1e-9))
    graded = [0.0, 1 / 64, 1 / 16, 1 / 8, 1 / 4, 1 / 2, 1.0]
    n = int(np.ceil((beta_max - 1.0) / h))
    graded += list(1.0 + (beta_max - 1.0) * np.arange(1, n + 1) / n)
    breaks = [0.0]
    for a, b in zip(graded[:-1], graded[1:]):
        k = int(np.ceil((b - a) / h - 1e-12))
        breaks += list(a + (b - a) * np.arange(1, k + 1) / k)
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



def reduced_kernels(body, lam, s, mode="direct", tau=None):
    """the four kernels from the cosine transforms of K_L and K_T only (everything is linear
    in K): F, F1, F2 are evaluated once at x = lambda(sigma + tau) and lambda(sigma - tau)."""
    nu = body.nu1
    tau = s if tau is None else tau
    xmax = 2 * lam
    TL = Transform(body.KL, xmax, mode)
    TT = Transform(body.KT, xmax, mode)
    p = lam * s[:, None] * np.ones((1, len(tau)))     # lambda sigma (row index i)
    q = lam * tau[None, :] * np.ones((len(s), 1))     # lambda tau (column index j)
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



# ----------------------------------------------------------------------------------------------
# section 4: micro-slip (stick circle 0 < rho < gamma = c/a, Coulomb slip annulus)
# ----------------------------------------------------------------------------------------------
class Normal:
    """normal (Hertz-type) problem of section 2 in the project's form:
    G(s) + (lam/pi) int_0^1 [F_N(lam(s-t)) + F_N(lam(s+t))] G(t) dt = C1 - s^2,  G(1) = 0;
    the paper's Phi0 is proportional to G (only ratios are used below)."""

    def __init__(self, body, lam, n=48):
        self.lam = lam
        x, wx = leggauss(n)
        self.t, self.w = (1 + x) / 2, wx / 2
        self.T = Transform(body.KN, 2 * lam + 2) if lam > 0 else None
        K = self.kernel(self.t)
        A = np.eye(n) + K * self.w
        g1 = np.linalg.solve(A, np.ones(n))
        g2 = np.linalg.solve(A, self.t ** 2)
        self.g1, self.g2 = g1, g2
        self.C1 = self.interp(np.array([1.0]), 1.0, 0.0)[0]   # placeholder, fixed below
        G1_1 = self._nys(np.array([1.0]), g1, lambda s: np.ones_like(s))[0]
        G2_1 = self._nys(np.array([1.0]), g2, lambda s: s ** 2)[0]
        self.C1 = G2_1 / G1_1
        self.G = self.C1 * g1 - g2

    def kernel(self, s):
        if self.T is None:
            return np.zeros((len(s), len(self.t)))
        p = self.lam * s[:, None]
        q = self.lam * self.t[None, :]
        return (self.lam / PI) * (self.T(p - q)[0] + self.T(p + q)[0])

    def _nys(self, s, g, rhs):
        return rhs(s) - (self.kernel(s) * self.w) @ g

    def interp(self, s, c1=None, dummy=None):
        if not hasattr(self, "G"):
            return np.zeros_like(s)
        return self.C1 * self._nys(s, self.g1, lambda x: np.ones_like(x)) - self._nys(s, self.g2, lambda x: x ** 2)

    def integral(self):
        return np.dot(self.w, self.G)


def microslip(body, lam, gamma, approx="A", n=32, m=40, normal=None):
    """stiff ('A') or soft ('B') approximation; returns P_x/(f P_z), Delta mu1 a/P_x,
    (1/2)[tau_zr - tau_ztheta](0)/(P_x/(pi a^2)), delta/f (paper's Tables 4-6)."""
    nu = body.nu1
    eps = nu / (2 - nu)
    nrm = normal or Normal(body, lam)
    x, wx = leggauss(n)
    s = gamma * (1 + x) / 2
    w = gamma * wx / 2
    xo, wo = leggauss(m)
    t = gamma + (1 - gamma) * (1 + xo) / 2
    wt = (1 - gamma) * wo / 2
    Phi_t = nrm.interp(t)
    Phi_g = nrm.interp(np.array([gamma]))[0]
    rows = np.concatenate([s, [gamma]])
    cols = np.concatenate([s, t])
    if lam > 0:
        kXX, kXY, kYX, kYY = reduced_kernels(body, lam, rows, tau=cols)
    else:
        kXX = kXY = kYX = kYY = np.zeros((n + 1, n + m))
    V = volterra_matrix(x, wx)
    c0 = -4 * np.sqrt(2 / PI)            # RHS of the X rows, Delta/a = 1
    In, Ii = slice(0, n), slice(n, n + m)
    # outer (known-shape) columns: X1 = -2 f Phi0, Psi1 = delta t^2 Phi0
    fX = lam * (kXX[:, Ii] * wt) @ (-2 * Phi_t)
    dX = lam * (kXY[:, Ii] * wt) @ (t ** 2 * Phi_t)
    fY = lam * (kYX[:, Ii] * wt) @ (-2 * Phi_t)
    dY = lam * (kYY[:, Ii] * wt) @ (t ** 2 * Phi_t)
    aXX = lam * kXX[:, In] * w
    aXY = lam * kXY[:, In] * w
    aYX = lam * kYX[:, In] * w
    aYY = lam * kYY[:, In] * w
    I = np.eye(n)
    if approx == "A":
        N = 2 * n + 2
        Mtx = np.zeros((N, N))
        rhs = np.zeros(N)
        Mtx[:n, :n] = (2 - nu) * I + aXX[:n]
        Mtx[:n, n:2 * n] = aXY[:n]
        Mtx[:n, 2 * n] = fX[:n]
        Mtx[:n, 2 * n + 1] = dX[:n]
        rhs[:n] = c0
        Mtx[n:2 * n, :n] = -nu * I + nu * V + aYX[:n]
        Mtx[n:2 * n, n:2 * n] = 4 * (1 - nu) / (2 - nu) * I + aYY[:n]
        Mtx[n:2 * n, 2 * n] = fY[:n]
        Mtx[n:2 * n, 2 * n + 1] = dY[:n]
        # Nystrom value at gamma: X1(g) = (c0 - row_g . z)/(2-nu) = rX . z + cX
        rX = -np.concatenate([aXX[n], aXY[n], [fX[n], dX[n]]]) / (2 - nu)
        cX = c0 / (2 - nu)
        # Psi1(g) = (2-nu)/(4(1-nu)) [nu X1(g) - nu/g int_0^g X1 - row_g . z]
        mean = np.concatenate([w / gamma, np.zeros(n), [0, 0]])
        rowY = np.concatenate([aYX[n], aYY[n], [fY[n], dY[n]]])
        k = (2 - nu) / (4 * (1 - nu))
        rP = k * (nu * rX - nu * mean - rowY)
        cP = k * nu * cX
        # (42a): X1(g) + 2 f Phi0(g) = 0 ; (42b): Psi1(g) - delta g^2 Phi0(g) = 0
        Mtx[2 * n] = rX
        Mtx[2 * n, 2 * n] += 2 * Phi_g
        rhs[2 * n] = -cX
        Mtx[2 * n + 1] = rP
        Mtx[2 * n + 1, 2 * n + 1] -= gamma ** 2 * Phi_g
        rhs[2 * n + 1] = -cP
        z = np.linalg.solve(Mtx, rhs)
        X1, Psi1, f, dlt = z[:n], z[n:2 * n], z[2 * n], z[2 * n + 1]
        Psi1_g = rP @ z + cP
    else:
        N = n + 1
        Mtx = np.zeros((N, N))
        rhs = np.zeros(N)
        Mtx[:n, :n] = (2 - nu) * I + aXX[:n]
        Mtx[:n, n] = fX[:n]
        rhs[:n] = c0
        rX = -np.concatenate([aXX[n], [fX[n]]]) / (2 - nu)
        cX = c0 / (2 - nu)
        Mtx[n] = rX
        Mtx[n, n] += 2 * Phi_g
        rhs[n] = -cX
        z = np.linalg.solve(Mtx, rhs)
        X1, f = z[:n], z[n]
        Psi1, dlt, Psi1_g = np.zeros(n), 0.0, 0.0
    Px = -np.sqrt(2 * PI) * (np.dot(w, X1) - 2 * f * np.dot(wt, Phi_t))      # P_x/(mu1 a^2)
    Pz = 4 * np.sqrt(PI / 2) * nrm.integral()                                 # P_z/(mu1 a^2)
    # stress at r = 0 from (39c): (1/2)(tau_zr - tau_zth)/mu1 = -(1/sqrt(2pi)) [ ... ]
    fitX, dfX = legendre_fit(s / gamma, X1)        # on the unit variable u = s/gamma
    IX = np.sum(w * (dfX(s / gamma) / gamma) / s)
    IPhi = -Phi_g / gamma + np.dot(wt, Phi_t / t ** 2)
    IPsi = 2 * np.dot(w, Psi1 / s ** 2) + Psi1_g / gamma
    IPhi3 = -gamma * Phi_g + 2 * np.dot(wt, Phi_t)
    tau0 = -(IX - 2 * f * IPhi + eps * IPsi + eps * dlt * IPhi3) / np.sqrt(2 * PI)
    return {"Px/fPz": Px / (f * Pz), "Delta mu1 a/Px": 1.0 / Px, "tau0": tau0 * PI / Px,
            "delta/f": dlt / f}


def microslip_tables(quick=False):
    print("== 6. micro-slip (section 4): stiff (A) and soft (B) approximations, a/H = 5")
    g = [0.2, 0.4, 0.6, 0.8]
    # Mindlin-Cattaneo check at a/H = 0
    b = Body(0.0, 0.3)
    for gm in (0.4, 0.8):
        r = microslip(b, 0.0, gm, "A")
        exact = (1 - gm ** 3, 3 * (2 - 0.3) * (1 - gm ** 2) / (16 * (1 - gm ** 3)), -1.5 / (1 + gm + gm * gm))
        print(f"   a/H = 0, c/a = {gm}: Px/fPz {r['Px/fPz']:.6f} (Cattaneo {exact[0]:.6f}), "
              f"Delta mu a/Px {r['Delta mu1 a/Px']:.6f} (Mindlin {exact[1]:.6f}), "
              f"tau(0) {r['tau0']:.6f} ({exact[2]:.6f}), delta/f {r['delta/f']:.1e}")
    paper = {
        "Table 4 (G=0, nu1=.3)": (Body(0.0, 0.3), {
            ("Px/fPz", "A"): [0.994, 0.946, 0.794, 0.475], ("Px/fPz", "B"): [0.994, 0.946, 0.793, 0.475],
            ("Delta mu1 a/Px", "B"): [0.103, 0.089, 0.075, 0.062],
            ("tau0", "A"): [-1.660, -1.419, -1.182, -0.972], ("tau0", "B"): [-1.676, -1.433, -1.192, -0.977],
            ("delta/f", "A"): [-0.202, -0.193, -0.168, -0.139]}),
        "Table 5 (G=.33, nu1=.33, nu0=.28)": (Body(0.33, 0.33, 0.28), {
            ("Px/fPz", "B"): [0.993, 0.942, 0.790, 0.480],
            ("Delta mu1 a/Px", "B"): [0.182, 0.166, 0.147, 0.128],
            ("tau0", "A"): [-1.415, -1.173, -0.959, -0.779], ("tau0", "B"): [-1.429, -1.186, -0.967, -0.784],
            ("delta/f", "A"): [-0.151, -0.141, -0.121, -0.099]}),
        "Table 6 (G=2, nu1=.3, nu0=.28)": (Body(2.0, 0.3, 0.28), {
            ("Px/fPz", "B"): [0.991, 0.931, 0.779, 0.497],
            ("Delta mu1 a/Px", "B"): [0.451, 0.423, 0.391, 0.359],
            ("tau0", "A"): [-1.057, -0.808, -0.629, -0.501], ("tau0", "B"): [-1.047, -0.798, -0.621, -0.495],
            ("delta/f", "A"): [0.108, 0.104, 0.086, 0.065]}),
    }
    for name, (body, ref) in paper.items():
        nrm = Normal(body, 5.0)
        res = {ap: [microslip(body, 5.0, gm, ap, normal=nrm) for gm in g] for ap in ("A", "B")}
        print(f"   {name}, c/a = {g}")
        for key in ("Px/fPz", "Delta mu1 a/Px", "tau0", "delta/f"):
            for ap in ("A", "B"):
                if key == "delta/f" and ap == "B":
                    continue
                mine = [r[key] for r in res[ap]]
                pr = ref.get((key, ap))
                prs = "   paper " + str(pr) if pr else "   (paper: blank)"
                print(f"      {key:15s} {ap}: {np.round(mine, 3)}{prs}")
        cx = solve(body, 5.0, n=48)
        print(f"      (no slip: C_x mu1 a / 2 = {cx / 2:.4f}, the c/a -> 1 limit of Delta mu1 a/Px)")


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
    row = [solve(Body(1 / 3, 0.33, 0.28), lam) for lam in (1.0, 2.0, 3.0, 4.0, 5.0)]
    print(f"   Case 2 with Gamma = 1/3 instead of 0.33, a/H = 1..5: {np.round(row, 4)}")
    # convergence in n at the hardest entry
    c48 = solve(cases["Case 1 (G=0, nu1=.3)"], 5.0, n=48)
    c80 = solve(cases["Case 1 (G=0, nu1=.3)"], 5.0, n=80)
    print(f"   convergence, Case 1, a/H = 5: n=48 {c48:.10f}  n=80 {c80:.10f}")

    cd = solve(Body(2.0, 0.3, 0.28), 5.0, n=60)
    cs = solve(Body(2.0, 0.3, 0.28), 5.0, n=60, mode="spline")
    print(f"   spline-tabulated transforms (used for a/H > 5) vs direct, Case 4, a/H = 5: {cs:.10f} vs {cd:.10f}")

    print("== 4c. thin layer on a rigid base: C_x mu1 a -> (2/pi)(H/a)")
    b1 = Body(0.0, 0.3)
    lam_list = [5.0, 10.0, 20.0] if quick else [5.0, 10.0, 20.0, 40.0]
    if LONG:
        lam_list.append(80.0)
    nodes = lambda lam: max(48, int(6 * lam))
    rat = []
    for lam in lam_list:
        c = solve(b1, lam, n=nodes(lam), mode="spline" if lam > 5 else "direct")
        lim = 2 / (PI * lam)
        rat.append(c / lim)
        print(f"   a/H = {lam:5.1f} (n={nodes(lam)}): C_x mu1 a = {c:.6f}; (2/pi)H/a = {lim:.6f}; ratio {c / lim:.6f};"
              f" (a/H)(1 - ratio) = {lam * (1 - c / lim):.5f}")
    L = np.array(lam_list)
    if len(L) >= 4:
        # (a/H)(1 - ratio) = c1 - c2 H/a + ...: Richardson on the last two
        d = L * (1 - np.array(rat))
        c1 = 2 * d[-1] - d[-2]
        print(f"   Richardson (last two): ratio = 1 - {c1:.3f} H/a + O((H/a)^2)")

    print("== 4d. Gamma > 0, a/H large: C_x mu1 a -> Gamma (2 - nu0)/4")
    for body in (Body(2.0, 0.3, 0.28), Body(0.33, 0.33, 0.28)):
        lim = body.gam * (2 - body.nu0) / 4
        # first-order perturbation (DERIVATION.md sec. 7): 1 - C/lim ~ -A'(0) ln(a/H) / (pi Gamma (2-nu0) a/H)
        h = 1e-5
        Ap = (body.combos()["A"](2 * h) - body.combos()["A"](h)) / h
        dev = []
        for lam in lam_list:
            c = solve(body, lam, n=nodes(lam), mode="spline" if lam > 5 else "direct")
            dev.append(lam * (1 - c / lim))
            print(f"   Gamma={body.gam}: a/H = {lam:5.1f} (n={nodes(lam)}): C_x mu1 a = {c:.6f}; limit {lim:.6f};"
                  f" (a/H)(1 - C/limit) = {dev[-1]:.5f}")
        slope = [(dev[i + 1] - dev[i]) / np.log(L[i + 1] / L[i]) for i in range(len(L) - 1)]
        print(f"   d[(a/H)(1-C/limit)]/d ln(a/H) between successive a/H: {np.round(slope, 4)};"
              f" first-order asymptotic slope -A'(0)/(pi Gamma (2-nu0)) = {-Ap / (PI * body.gam * (2 - body.nu0)):.4f}"
              f" (A'(0) = {Ap:.4f}; agreement only ~10-20% at these a/H, see DERIVATION.md sec. 9)")

    print("== 5. surface tractions, Case 1 and Case 4 at a/H = 1 (normalised by P_x/(pi a^2))")
    rho = np.array([0.0, 0.3, 0.6, 0.9])
    for name in ("Case 1 (G=0, nu1=.3)", "Case 4 (G=2, nu1=.3, nu0=.28)"):
        body = cases[name]
        C, s, w, X, Y = solve(body, 1.0, n=48, return_all=True)
        q0, q2, e0, e2 = tractions(body, s, w, X, Y, rho)
        print(f"   {name}: edge coefficients q0 ~ {e0:.5f}/sqrt(1-rho^2), q2 ~ {e2:.5f} rho^2/sqrt(1-rho^2)")
        print(f"      rho = {rho}:  q0 = {np.round(q0, 5)}  q2 = {np.round(q2, 5)}")


    microslip_tables(quick)


LONG = "--long" in sys.argv

if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
