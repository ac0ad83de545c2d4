"""Symbolic derivation of the layered half-space response functions (sympy).

Plane-strain Fourier mode exp(i k x) (the 3-D multiplier of a layered half-space depends on |k|
only, so the same functions serve the Hankel transforms of the axisymmetric and cos/sin(theta)
problems). Layer 0 < z < H (mu1, nu1), substrate z > H (mu0, nu0) or rigid; z points into the
body. H = 1, so k = beta. E stands for exp(-beta).

Run: python3 docs/derivation/kernels.py   (prints the closed forms used in src/kernels/)
"""
import sympy as sp

b, E, z = sp.symbols('beta E z', positive=True)
nu1, nu0, G = sp.symbols('nu1 nu0 Gamma', positive=True)   # G = mu1/mu0
mu1 = sp.Integer(1)
mu0 = 1 / G

def fields(coeffs, mu, nu, growing):
    """General solution: u_x = i X(z) e^{ikx}, u_z = Z(z) e^{ikx}.

    decaying part (a + b z) e^{-kz}; growing part written as (c + d (z-1)) e^{k(z-1)} so that
    only bounded exponentials appear."""
    k = b
    lam = 2 * mu * nu / (1 - 2 * nu)
    a1, a2, a3, a4 = sp.symbols('p1 p2 p3 p4')
    # find the relations by plugging a generic decaying ansatz
    ed = sp.exp(-k * z)
    eg = sp.exp(k * (z - 1))
    X = (a1 + a2 * z) * ed
    Z = (a3 + a4 * z) * ed
    def navier(X, Z):
        ex = mu * (sp.diff(X, z, 2) - k**2 * X) + (lam + mu) * k * (-k * X + sp.diff(Z, z))
        ez = mu * (sp.diff(Z, z, 2) - k**2 * Z) + (lam + mu) * (-k * sp.diff(X, z) + sp.diff(Z, z, 2))
        return ex, ez
    ex, ez = navier(X, Z)
    eqs = [sp.simplify(e / ed) for e in (ex, ez)]
    eqs = sum([sp.Poly(sp.expand(e), z).all_coeffs() for e in eqs], [])
    sol_d = sp.solve(eqs, [a3, a4], dict=True)[0]
    Xd, Zd = X, Z.subs(sol_d)
    # growing
    X = (a1 + a2 * (z - 1)) * eg
    Z = (a3 + a4 * (z - 1)) * eg
    ex, ez = navier(X, Z)
    eqs = [sp.simplify(e / eg) for e in (ex, ez)]
    eqs = sum([sp.Poly(sp.expand(e), z).all_coeffs() for e in eqs], [])
    sol_g = sp.solve(eqs, [a3, a4], dict=True)[0]
    Xg, Zg = X, Z.subs(sol_g)
    c = coeffs
    Xt = Xd.subs({a1: c[0], a2: c[1]})
    Zt = Zd.subs({a1: c[0], a2: c[1]})
    if growing:
        Xt += Xg.subs({a1: c[2], a2: c[3]})
        Zt += Zg.subs({a1: c[2], a2: c[3]})
    div = -k * Xt + sp.diff(Zt, z)
    szz = lam * div + 2 * mu * sp.diff(Zt, z)
    sxz = mu * (sp.diff(Xt, z) + k * Zt)   # sigma_xz = i * sxz
    return Xt, Zt, szz, sxz

def at(expr, zz):
    e = expr.subs(z, zz)
    e = e.subs(sp.exp(-b), E).subs(sp.exp(b * (zz - 1)), E if zz == 0 else 1)
    e = e.replace(sp.exp, lambda arg: E ** sp.simplify(-arg / b))
    return sp.simplify(e)

L = sp.symbols('l1:5')
S = sp.symbols('s1:3')
X1, Z1, szz1, sxz1 = fields(L, mu1, nu1, True)
X0, Z0, szz0, sxz0 = fields(S, mu0, nu0, False)

def solve(surface_szz, surface_sxz, rigid):
    eqs = [at(szz1, 0) - surface_szz, at(sxz1, 0) - surface_sxz]
    if rigid:
        eqs += [at(X1, 1), at(Z1, 1)]
        unknowns = list(L)
    else:
        eqs += [at(X1, 1) - at(X0, 1), at(Z1, 1) - at(Z0, 1),
                at(szz1, 1) - at(szz0, 1), at(sxz1, 1) - at(sxz0, 1)]
        unknowns = list(L) + list(S)
    sol = sp.solve(eqs, unknowns, dict=True)[0]
    out = {}
    for name, e, zz in [('X0', X1, 0), ('Z0', Z1, 0), ('szzH', szz1, 1), ('sxzH', sxz1, 1)]:
        out[name] = sp.factor(sp.simplify(at(e, zz).subs(sol)))
    return out

if __name__ == '__main__':
    for rigid in (True, False):
        tag = 'rigid' if rigid else 'elastic'
        n = solve(-1, 0, rigid)      # unit pressure p = 1 (sigma_zz(0) = -1)
        t = solve(0, -1, rigid)      # unit shear traction q = 1 on the body (sigma_xz(0) = -i)
        kn = sp.factor(sp.simplify(b * n['Z0'] / (1 - nu1) - 1))
        kl = sp.factor(sp.simplify(b * t['X0'] / (1 - nu1) - 1))
        print(f'--- {tag}')
        print('K_N =', kn)
        print('K_L =', kl)
        print('normal: szz(H)/p =', n['szzH'])
        print('normal: sxz(H)/p (sigma_xz = i*this) =', n['sxzH'])
        print('normal: coupling X0 =', n['X0'])
        print('tang: szz(H)/q =', t['szzH'])
        print('tang: sxz(H)/q =', t['sxzH'])
