"""Symbolic derivation of the layered half-space field at any depth (sympy).

One plane-strain Fourier mode exp(i k x) of surface traction on a layer 0 < z < H (mu1, nu1)
bonded to a substrate z > H (mu0 = mu1/Gamma, nu0), z into the body; H = 1, mu1 = 1, so
k = beta. The layer takes the four solutions written with exp(-k z) and exp(-k (1 - z)), the
substrate the two with exp(-k (z - 1)): only decaying exponentials appear.

Displacements u_x = i X(z) e^{ikx}, u_z = Z(z) e^{ikx}; stresses sigma_zz, sigma_xx (real) and
sigma_xz = i * sxz (the convention of docs/derivation/kernels.py and kernels::boundary_system).
Scaled unknowns: P1 = k p1 etc., so that k X (= mu1 xi u_x) is finite at k -> 0.

Run: python3 docs/derivation/fields.py   (prints the closed forms used in src/kernels/depth.rs)
"""
import sympy as sp

b, E = sp.symbols('beta E', positive=True)       # E = exp(-beta)
z = sp.symbols('z', real=True)                   # depth over H
nu1, nu0, G = sp.symbols('nu1 nu0 Gamma', positive=True)
k1, k0 = 3 - 4 * nu1, 3 - 4 * nu0
l = (G * k0 - k1) / (1 + G * k0)
m = (G - 1) / (G + k1)
D = 1 - (l + m + 4 * m * b**2) * E**2 + l * m * E**4


def stresses(mu, nu, X, Z):
    """(sigma_zz, sigma_xx, sxz) of the mode; sigma_yy = nu (sigma_xx + sigma_zz) (plane strain)."""
    lam = 2 * mu * nu / (1 - 2 * nu)
    dX, dZ = sp.diff(X, z), sp.diff(Z, z)
    div = -b * X + dZ
    return lam * div + 2 * mu * dZ, lam * div + 2 * mu * (-b * X), mu * (dX + b * Z)


def navier(mu, nu, X, Z):
    lam = 2 * mu * nu / (1 - 2 * nu)
    ex = mu * (sp.diff(X, z, 2) - b**2 * X) + (lam + mu) * b * (-b * X + sp.diff(Z, z))
    ez = mu * (sp.diff(Z, z, 2) - b**2 * Z) + (lam + mu) * (-b * sp.diff(X, z) + sp.diff(Z, z, 2))
    return sp.simplify(ex), sp.simplify(ez)


P1, P2, Q1, Q2, S1, S2 = sp.symbols('P1 P2 Q1 Q2 S1 S2')
ed, eg, es = sp.exp(-b * z), sp.exp(b * (z - 1)), sp.exp(-b * (z - 1))
# layer: decaying (P) and "growing" written as exp(-k (1 - z)) (Q); substrate: S
X1 = ((P1 + P2 * b * z) * ed + (Q1 + Q2 * b * (z - 1)) * eg) / b
Z1 = ((-P1 - k1 * P2 - P2 * b * z) * ed + (Q1 - k1 * Q2 + Q2 * b * (z - 1)) * eg) / b
X0 = (S1 + S2 * b * (z - 1)) * es / b
Z0 = (-S1 - k0 * S2 - S2 * b * (z - 1)) * es / b
assert navier(1, nu1, X1, Z1) == (0, 0) and navier(1 / G, nu0, X0, Z0) == (0, 0)
szz1, sxx1, sxz1 = stresses(1, nu1, X1, Z1)
szz0, sxx0, sxz0 = stresses(1 / G, nu0, X0, Z0)


def at(e, zz):
    return sp.simplify(e.subs(z, zz).subs(sp.exp(-b), E))


def solve(p, q, rigid=False):
    """coefficients for sigma_zz(0) = -p, sxz(0) = -q (sigma_xz(0) = -i q)."""
    eqs = [at(szz1, 0) + p, at(sxz1, 0) + q]
    if rigid:
        eqs += [at(X1, 1), at(Z1, 1)]
        return sp.solve(eqs, [P1, P2, Q1, Q2], dict=True)[0]
    eqs += [at(X1, 1) - at(X0, 1), at(Z1, 1) - at(Z0, 1),
            at(szz1, 1) - at(szz0, 1), at(sxz1, 1) - at(sxz0, 1)]
    return sp.solve(eqs, [P1, P2, Q1, Q2, S1, S2], dict=True)[0]


def coupling():
    """K_C: mu1 xi X(0) = (1 - 2 nu1)/2 (1 + K_C) under pressure; reciprocity under shear."""
    n, t = solve(1, 0), solve(0, 1)
    x0 = sp.simplify(b * at(X1, 0).subs(n))
    z0 = sp.simplify(b * at(Z1, 0).subs(t))
    assert sp.simplify(x0 - z0) == 0, 'reciprocity'
    kc = sp.factor(sp.simplify(x0 / ((1 - 2 * nu1) / 2) - 1))
    num = sp.factor(sp.simplify(kc * D / E**2))
    c2 = 8 * (1 - nu1) * m / (1 - 2 * nu1)
    c0 = -16 * (1 - nu1)**2 * ((1 - 2 * nu1) - G * (1 - 2 * nu0)) / (
        (1 - 2 * nu1) * (G + k1) * (1 + G * k0))
    assert sp.simplify(num - (c2 * b**2 + c0)) == 0, 'K_C constants'
    hom = {G: 1, nu0: nu1}
    assert sp.simplify(kc.subs(hom)) == 0
    lim = sp.simplify((1 + kc).subs(b, 0).subs(E, 1))
    assert sp.simplify(lim - G * (1 - 2 * nu0) / (1 - 2 * nu1)) == 0
    # rigid base: the Gamma -> 0 limit of the same formula
    nr, tr = solve(1, 0, rigid=True), solve(0, 1, rigid=True)
    kr = sp.simplify(b * at(X1, 0).subs(nr) / ((1 - 2 * nu1) / 2) - 1)
    assert sp.simplify(kr - kc.subs(G, 0)) == 0, 'rigid base = Gamma -> 0'
    print('K_C = E^2 (c2 beta^2 + c0) / D with')
    print('  c2 =', sp.factor(c2))
    print('  c0 =', sp.factor(c0))
    print('  1 + K_C(0) =', lim)



def field_formulas():
    """the stresses of the decaying-exponential basis in closed form (no lambda = 2 mu nu/(1 - 2 nu),
    which diverges at nu = 1/2): with t = beta z, s = beta (z - 1), ed = exp(-t), eg = exp(s)."""
    t = b * z
    s_ = b * (z - 1)
    ed_, eg_ = sp.exp(-t), sp.exp(s_)
    U = sp.expand(b * X1)
    W = sp.expand(b * Z1)
    forms = {
        'U': (P1 + P2 * t) * ed_ + (Q1 + Q2 * s_) * eg_,
        'W': (-P1 - k1 * P2 - P2 * t) * ed_ + (Q1 - k1 * Q2 + Q2 * s_) * eg_,
        'szz': (2 * P1 + 4 * (1 - nu1) * P2 + 2 * P2 * t) * ed_
        + (2 * Q1 - 4 * (1 - nu1) * Q2 + 2 * Q2 * s_) * eg_,
        'sxx': (-2 * P1 + 4 * nu1 * P2 - 2 * P2 * t) * ed_
        + (-2 * Q1 - 4 * nu1 * Q2 - 2 * Q2 * s_) * eg_,
        'syy': 4 * nu1 * (P2 * ed_ - Q2 * eg_),
        'sxz': (-2 * P1 - 2 * (1 - 2 * nu1) * P2 - 2 * P2 * t) * ed_
        + (2 * Q1 - 2 * (1 - 2 * nu1) * Q2 + 2 * Q2 * s_) * eg_,
    }
    truth = {'U': U, 'W': W, 'szz': szz1, 'sxx': sxx1, 'syy': nu1 * (sxx1 + szz1), 'sxz': sxz1}
    for k in forms:
        assert sp.simplify(forms[k] - truth[k]) == 0, k
    # substrate: same forms with (S1, S2, nu0, kappa0), stresses scaled by mu0 = 1/Gamma
    tp = b * (z - 1)
    es_ = sp.exp(-tp)
    sub = {
        'szz': (2 * S1 + 4 * (1 - nu0) * S2 + 2 * S2 * tp) * es_ / G,
        'sxx': (-2 * S1 + 4 * nu0 * S2 - 2 * S2 * tp) * es_ / G,
        'syy': 4 * nu0 * S2 * es_ / G,
        'sxz': (-2 * S1 - 2 * (1 - 2 * nu0) * S2 - 2 * S2 * tp) * es_ / G,
    }
    tsub = {'szz': szz0, 'sxx': sxx0, 'syy': nu0 * (sxx0 + szz0), 'sxz': sxz0}
    for k in sub:
        assert sp.simplify(sub[k] - tsub[k]) == 0, 'substrate ' + k
    print('basis stresses: closed forms verified (layer and substrate)')


def stable_coefficients():
    """the coefficients in the forms of src/kernels/depth.rs, with a_l = 1 - l E^2,
    a_m = 1 - m E^2, c = 4 (1 - nu1)/((Gamma + kappa1)(1 + Gamma kappa0)); P1, P2 the layer's
    decaying coefficients minus those of the homogeneous half-space, R = S/Gamma (= mu0 S)."""
    al, am = 1 - l * E**2, 1 - m * E**2
    c = 4 * (1 - nu1) / ((G + k1) * (1 + G * k0))
    e2 = E**2
    forms = {
        (1, 0): {  # pressure
            P1: e2 / 4 * (k1 * l * am - m * al) + e2 * b * m * (k1 - 1) / 2 + e2 * b**2 * k1 * m,
            P2: -e2 * l * am / 2 - e2 * b * m - 2 * e2 * b**2 * m,
            Q1: E / 4 * (l * am - k1 * m * al) - E * b * m * (k1 - l * e2) / 2,
            Q2: -E * m * (al / 2 + b),
            S1: E * c * ((k0 * k1 - 1) / 4 + (nu1 - nu0) * e2)
            - b * E * c / 2 * ((1 + k0) + (G - 1) * k0 * (1 - e2)),
            S2: -(1 - l) * E / 2 * (am + 2 * m * b * e2),
        },
        (0, 1): {  # in-plane shear, sxz(0) = -1
            P1: e2 / 4 * (k1 * l * am + m * al) - e2 * b * m * (k1 + 1) / 2 + e2 * b**2 * k1 * m,
            P2: -e2 * l * am / 2 + e2 * b * m - 2 * e2 * b**2 * m,
            Q1: E / 4 * (l * am + k1 * m * al) - E * b * m * (k1 + l * e2) / 2,
            Q2: E * m * (al / 2 - b),
            S1: E * c / 2 * (G * k0 * (1 - e2) + (k0 * k1 + 1) / 2 + e2 * (k0 + k1) / 2)
            - b * E * c / 2 * ((1 + G * k0) + (G - 1) * k0 * e2),
            S2: -(1 - l) * E / 2 * (am - 2 * m * b * e2),
        },
    }
    hom = {G: 1, nu0: nu1}
    for (p, q), f in forms.items():
        sol = solve(p, q)
        for k, v in f.items():
            exact = sol[k]
            if k in (P1, P2):
                exact = exact - sol[k].subs(hom)
            if k in (S1, S2):
                exact = exact / G
            assert sp.simplify(exact - v / D) == 0, (p, q, k)
        rig = solve(p, q, rigid=True)
        for k in (P1, P2, Q1, Q2):
            exact = rig[k] - (sol[k].subs(hom) if k in (P1, P2) else 0)
            assert sp.simplify(exact - (f[k] / D).subs(G, 0)) == 0, ('rigid', p, q, k)
        print('load (p, q) =', (p, q), ': homogeneous P1, P2 =',
              sp.simplify(sol[P1].subs(hom)), sp.simplify(sol[P2].subs(hom)))
    print('stable coefficient forms verified (P - P_hom, Q, S/Gamma) for pressure and shear;'
          ' the rigid base is their Gamma -> 0 limit')


def antiplane():
    """u_y = W(z) e^{ikx}: layer (T1 e^{-kz} + T2 e^{-k(1-z)})/k, substrate T3 e^{-k(z-1)}/k;
    sigma_yz = mu W', sigma_xy = i k mu W; load sigma_yz(0) = -1."""
    T1, T2, T3 = sp.symbols('T1 T2 T3')
    g = (G - 1) / (G + 1)
    W1 = (T1 * ed + T2 * eg) / b
    W0 = T3 * es / b
    syz1, syz0 = sp.diff(W1, z), sp.diff(W0, z) / G
    sol = sp.solve([at(syz1, 0) + 1, at(W1, 1) - at(W0, 1), at(syz1, 1) - at(syz0, 1)],
                   [T1, T2, T3], dict=True)[0]
    assert sp.simplify(sol[T1] - 1 / (1 - g * E**2)) == 0
    assert sp.simplify(sol[T2] - g * E / (1 - g * E**2)) == 0
    assert sp.simplify(sol[T3] / G - 2 * E / ((G + 1) * (1 - g * E**2))) == 0
    rig = sp.solve([at(syz1, 0) + 1, at(W1, 1)], [T1, T2], dict=True)[0]
    assert sp.simplify(rig[T1] - sol[T1].subs(G, 0)) == 0
    assert sp.simplify(rig[T2] - sol[T2].subs(G, 0)) == 0
    print('antiplane: T1 = 1/(1 - g E^2), T2 = g E/(1 - g E^2), T3/Gamma = 2E/((1+Gamma)(1 - g E^2)),'
          ' g = (Gamma-1)/(Gamma+1); rigid base = Gamma -> 0')


def half_space():
    """the homogeneous half-space: (c0 + c1 t) e^{-t}, t = k z, for each component."""
    out = {}
    for tag, (p, q) in [('pressure', (1, 0)), ('shear', (0, 1))]:
        sol = solve(p, q)
        hom = {G: 1, nu0: nu1}
        h = {k: sp.simplify(v.subs(hom)) for k, v in sol.items()}
        t = sp.symbols('t')
        for name, e in [('U', b * X1), ('W', b * Z1), ('szz', szz1), ('sxx', sxx1),
                        ('syy', nu1 * (sxx1 + szz1)), ('sxz', sxz1)]:
            v = sp.simplify(e.subs(h).subs(z, t / b) * sp.exp(t))
            out[(tag, name)] = sp.expand(v)
            print(f'  half-space {tag:8s} {name:3s}: ({sp.expand(v)}) e^-t')
    return out


def references():
    """40-digit values of the whole field (twin convention: U = beta X, W = beta Z, szz, sxx,
    syy, sxz) for a very stiff layer at small beta, where the closed forms' cancellation would
    show: printed as the table of tests/fields_depth.rs."""
    cases = []
    subs = {G: sp.Integer(1000), nu1: sp.Rational(3, 10), nu0: sp.Rational(28, 100)}
    for tag, (p, q) in [('pressure', (1, 0)), ('shear', (0, 1))]:
        sol = solve(p, q)
        for beta in [sp.Rational(1, 10000), sp.Rational(1, 100), sp.Rational(1, 2)]:
            vals = {k: v.subs(subs).subs(E, sp.exp(-beta)).subs(b, beta) for k, v in sol.items()}
            for depth in [sp.Integer(0), sp.Rational(3, 10), sp.Integer(1), sp.Rational(3, 2)]:
                if depth <= 1:
                    es = [b * X1, b * Z1, szz1, sxx1, nu1 * (sxx1 + szz1), sxz1]
                else:
                    es = [b * X0, b * Z0, szz0, sxx0, nu0 * (sxx0 + szz0), sxz0]
                row = [sp.N(e.subs(subs).subs(vals).subs(b, beta).subs(z, depth), 40) for e in es]
                cases.append((tag, float(beta), float(depth), row))
    print('// (load, beta, depth, [U, W, szz, sxx, syy, sxz]) for Gamma = 1000, nu1 = 0.3, nu0 = 0.28')
    for tag, beta, depth, row in cases:
        print(f'    ({tag == "shear"}, {beta:e}, {depth}, [' + ', '.join(f'{float(v):.17e}' for v in row) + ']),')


if __name__ == '__main__':
    coupling()
    field_formulas()
    stable_coefficients()
    antiplane()
    half_space()
    references()
