#!/usr/bin/python3
"""
Linear stability of a flat two-phase interface on a square SPH particle lattice
for the discrete Hamiltonian  E = E_c (compressional) + E_s (surface).

2D, doubly periodic (minimum image).  Everything is in SI-like code units:
dx = 0.01, rho0 = 1, m = rho0 dx^2, sigma = 1.

  rho_a  = sum_b m W_ab                       (summation density, incl. self)
  u(rho) = cs^2 [ln(rho/rho0) + rho0/rho - 1] + pb (1/rho0 - 1/rho)
           (du/drho = p/rho^2,  p = cs^2 (rho - rho0) + pb)
  E_c    = sum_a m u(rho_a)
  n_a    = sum_b V_b (c_b - c_a) grad_a W^s_ab
  E_s    = sigma sum_a V_a sqrt(|n_a|^2 + eps^2),  eps = 1e-6/h_s
  V_a    = dx^2 (baseline, 'fixed')  or  m/rho_a ('rho', remedy b)

Usage:  /usr/bin/python3 flat_lattice_stability.py [selftest|table|min|verlet|all]
(`table` takes about 15 min on 2 cores; its output is stored in
reports/results/static_interface/flat_lattice_stability.txt, read in docs/formulation.md §4.)
"""
import sys, time
import numpy as np
import scipy.optimize as so

DX = 0.01
RHO0 = 1.0
M = RHO0 * DX**2
SIGMA = 1.0


# ----------------------------------------------------------------------------- kernels
class Kernel:
    """W(r) = sd/h^2 f(q), q=r/h.  Provides W, W'(r), W''(r)."""

    def __init__(self, kind, hdx):
        self.kind, self.hdx = kind, hdx
        self.h = hdx * DX
        if kind == 'quintic':          # Morris 1996, support 3h
            self.sd, self.qmax = 7.0 / (478.0 * np.pi), 3.0
        elif kind == 'wendland':       # Wendland C2, support 2h
            self.sd, self.qmax = 7.0 / (4.0 * np.pi), 2.0
        else:
            raise ValueError(kind)
        self.support = self.qmax * self.h

    def _f(self, q, order):
        if self.kind == 'quintic':
            t3, t2, t1 = [np.clip(a - q, 0.0, None) for a in (3.0, 2.0, 1.0)]
            if order == 0:
                return t3**5 - 6 * t2**5 + 15 * t1**5
            if order == 1:
                return -5 * t3**4 + 30 * t2**4 - 75 * t1**4
            return 20 * t3**3 - 120 * t2**3 + 300 * t1**3
        t = np.clip(1.0 - 0.5 * q, 0.0, None)
        if order == 0:
            return t**4 * (2 * q + 1)
        if order == 1:
            return -5.0 * q * t**3
        return -5.0 * t**2 * (1.0 - 2.0 * q)

    def W(self, r):
        return self.sd / self.h**2 * self._f(r / self.h, 0)

    def dW(self, r):
        return self.sd / self.h**3 * self._f(r / self.h, 1)

    def d2W(self, r):
        return self.sd / self.h**4 * self._f(r / self.h, 2)

    def label(self):
        return '%s%.1f' % ('Q' if self.kind == 'quintic' else 'W', self.hdx)


# ----------------------------------------------------------------------------- geometry
def lattice(nx, ny):
    """Cell-centred square lattice; index a = j*nx + i (j = row).  Colour band."""
    jj, ii = np.meshgrid(np.arange(ny), np.arange(nx), indexing='ij')
    X = np.stack([(ii + 0.5) * DX, (jj + 0.5) * DX], -1).reshape(-1, 2)
    L = np.array([nx * DX, ny * DX])
    y = X[:, 1]
    c = ((y > L[1] / 4) & (y < 3 * L[1] / 4)).astype(float)
    return X, L, c, jj.ravel(), ii.ravel()


def build_pairs(X, L, cut):
    """Directed pair list (i != j) with minimum-image distance < cut."""
    d = X[:, None, :] - X[None, :, :]
    d -= L * np.round(d / L)
    r2 = (d**2).sum(-1)
    mask = r2 < cut**2
    np.fill_diagonal(mask, False)
    return np.nonzero(mask)


def pair_geom(X, L, i, j):
    d = X[i] - X[j]
    d -= L * np.round(d / L)
    r = np.sqrt((d**2).sum(-1))
    return d, r


def scatter(idx, vals, N):
    """sum of vals (P,) or (P,2) into N bins."""
    if vals.ndim == 1:
        return np.bincount(idx, vals, N)
    return np.stack([np.bincount(idx, vals[:, k], N) for k in range(vals.shape[1])], -1)


# ----------------------------------------------------------------------------- model
class Model:
    def __init__(self, nx=12, ny=40, kf=('quintic', 1.5), ks=None, cs=20.0, pb=0.0,
                 vmode='fixed', name='baseline'):
        self.nx, self.ny = nx, ny
        self.X0, self.L, self.c, self.row, self.col = lattice(nx, ny)
        self.N = len(self.X0)
        self.kf = Kernel(*kf)
        self.ks = Kernel(*(ks if ks is not None else kf))
        self.cs, self.pb, self.vmode, self.name = cs, pb, vmode, name
        self.cut = max(self.kf.support, self.ks.support)
        assert np.all(self.L > 2 * self.cut), 'box must exceed twice the kernel support'
        self.pairs = None

    def fix_pairs(self, X, margin=1.15):
        self.pairs = build_pairs(X, self.L, self.cut * margin)

    # --- formula: summation density
    def density(self, r, i):
        return M * self.kf.W(0.0) + scatter(i, M * self.kf.W(r), self.N)

    # --- formula: EOS and internal energy per unit mass
    def u(self, rho):
        return (self.cs**2 * (np.log(rho / RHO0) + RHO0 / rho - 1.0)
                + self.pb * (1.0 / RHO0 - 1.0 / rho))

    def p(self, rho):
        return self.cs**2 * (rho - RHO0) + self.pb

    # --- formula: gradient of any F(rho_1..rho_N) given B_b = dF/drho_b
    #     dF/dx_k = sum_b (B_k + B_b) m W'(r_kb) (x_k - x_b)/r_kb
    def density_functional_grad(self, B, d, r, i, j):
        w = (B[i] + B[j]) * M * self.kf.dW(r) / r
        return scatter(i, w[:, None] * d, self.N)

    # --- energy (and gradient); returns dict
    def evaluate(self, X, grad=True, rebuild=False):
        if rebuild or self.pairs is None:
            i, j = build_pairs(X, self.L, self.cut)
        else:
            i, j = self.pairs
        d, r = pair_geom(X, self.L, i, j)
        N, c = self.N, self.c
        rho = self.density(r, i)
        Ec = M * self.u(rho).sum()
        # colour-difference normal
        V = np.full(N, DX**2) if self.vmode == 'fixed' else M / rho
        ks = self.ks
        dWs = ks.dW(r)
        g = (dWs / r)[:, None] * d                # grad_i W_ij
        dc = c[j] - c[i]
        n = scatter(i, (V[j] * dc)[:, None] * g, N)
        eps = 1e-6 / ks.h
        s = np.sqrt((n**2).sum(-1) + eps**2)
        Es = SIGMA * (V * s).sum()
        out = dict(E=Ec + Es, Ec=Ec, Es=Es, rho=rho, n=n)
        if not grad:
            return out
        # grad E_c = pressure force (minus sign)
        gc = self.density_functional_grad(M * self.p(rho) / rho**2, d, r, i, j)
        # grad E_s, V held fixed: sigma sum_b V_k V_b (c_b-c_k) H_kb (nhat_k + nhat_b)
        nhat = n / s[:, None]
        w = nhat[i] + nhat[j]
        rr = d / r[:, None]
        rw = (rr * w).sum(-1)
        Hw = (ks.d2W(r) * rw)[:, None] * rr + (dWs / r)[:, None] * (w - rw[:, None] * rr)
        gs = scatter(i, (SIGMA * V[i] * V[j] * dc)[:, None] * Hw, N)
        if self.vmode == 'rho':
            # dE_s/dV_b = sigma s_b + sigma sum_a V_a (c_b - c_a) nhat_a . grad_a W_ab
            A = SIGMA * s + scatter(j, SIGMA * V[i] * dc * (nhat[i] * g).sum(-1), N)
            B = -A * M / rho**2                   # dV_b/drho_b = -m/rho_b^2
            gs = gs + self.density_functional_grad(B, d, r, i, j)
        out.update(grad=gc + gs, gc=gc, gs=gs)
        return out

    def row_force_y(self, X):
        g = self.evaluate(X)['grad']
        return -np.bincount(self.row, g[:, 1], self.ny)


# ----------------------------------------------------------------------------- self test
def selftest(verbose=True):
    """Central finite differences of the energy vs. the analytic gradient."""
    rng = np.random.default_rng(1)
    cases = [Model(name='baseline'),
             Model(pb=2 / 0.015, name='pb'),
             Model(vmode='rho', name='V=m/rho'),
             Model(ks=('wendland', 2.0), vmode='rho', pb=50.0, name='Wend2+rho+pb')]
    worst = 0.0
    res = []
    for mdl in cases:
        X = mdl.X0 + 0.05 * DX * rng.standard_normal(mdl.X0.shape)
        mdl.fix_pairs(X)
        ev = mdl.evaluate(X)
        errs = []
        for part, key in (('E', 'grad'), ('Ec', 'gc'), ('Es', 'gs')):
            G = ev[key]
            for t in range(6):
                if t < 3:   # random direction
                    v = rng.standard_normal(X.shape)
                else:       # single component of an interface particle
                    v = np.zeros(X.shape)
                    a = rng.choice(np.nonzero(np.isin(mdl.row, [9, 10, 29, 30]))[0])
                    v[a, rng.integers(2)] = 1.0
                h = 1e-5 * DX
                fd = (mdl.evaluate(X + h * v, grad=False)[part]
                      - mdl.evaluate(X - h * v, grad=False)[part]) / (2 * h)
                an = (G * v).sum()
                scale = max(abs(an), abs(fd), 1e-300)
                errs.append(abs(fd - an) / scale)
        e = max(errs)
        worst = max(worst, e)
        res.append((mdl.name, e))
        if verbose:
            print('  FD check %-14s max rel err %.2e' % (mdl.name, e))
    return worst, res


# ----------------------------------------------------------------------------- equilibria
def row_equilibrium(mdl, X=None, tol=1e-10, itmax=20, maxshift=0.2):
    """1D equilibrium: each row moves rigidly in y (ny DOF).
    Step 1: L-BFGS minimisation of E over the row offsets (pairs rebuilt each call),
            which finds the row-space local MINIMUM reachable downhill from the lattice.
    Step 2: if that minimum is within maxshift*dx of the lattice, polish with Newton.
    If the downhill path runs away (rows merge), the lattice has no nearby stable
    row equilibrium; we then return the perfect lattice (flag 'runaway') so the
    Hessian is evaluated there (the linearisation then describes the initial growth)."""
    X = mdl.X0.copy() if X is None else X.copy()
    ny = mdl.ny

    def Xof(dl):
        Y = X.copy()
        Y[:, 1] += dl[mdl.row]
        return Y

    def fg(dl):
        ev = mdl.evaluate(Xof(dl), rebuild=True)
        return ev['E'], np.bincount(mdl.row, ev['grad'][:, 1], ny)
    mdl.pairs = None
    F0 = -fg(np.zeros(ny))[1]
    r = so.minimize(fg, np.zeros(ny), jac=True, method='L-BFGS-B',
                    options=dict(maxiter=5000, ftol=1e-16, gtol=1e-14))
    dmin = r.x - r.x.mean()
    info = dict(E_lat=fg(np.zeros(ny))[0], E_rowmin=r.fun, shift_rowmin=np.abs(dmin).max() / DX,
                Es_rowmin=mdl.evaluate(Xof(dmin), grad=False, rebuild=True)['Es'])
    if np.abs(dmin).max() > maxshift * DX:
        info['status'] = 'runaway'
        mdl.fix_pairs(X)
        return X, np.zeros(ny), F0, F0, info
    delta = dmin.copy()
    mdl.fix_pairs(Xof(delta))
    for it in range(itmax):
        F = mdl.row_force_y(Xof(delta))
        if np.abs(F).max() < tol * np.abs(F0).max() + 1e-14:
            break
        hd = 1e-6 * DX
        K = np.zeros((ny, ny))
        for k in range(ny):
            e = np.zeros(ny); e[k] = hd
            K[:, k] = -(mdl.row_force_y(Xof(delta + e)) - mdl.row_force_y(Xof(delta - e))) / (2 * hd)
        K = 0.5 * (K + K.T)
        step = np.linalg.lstsq(K, F, rcond=1e-10)[0]
        step -= step.mean()
        delta += step
    F = mdl.row_force_y(Xof(delta))
    info['status'] = 'row-eq'
    return Xof(delta), delta, F0, F, info


# ----------------------------------------------------------------------------- Hessian
def hessian(mdl, X, parts=False):
    """Central differences of the analytic gradient (pairs frozen)."""
    mdl.fix_pairs(X)
    n = X.size
    hd = 1e-6 * DX
    K = np.zeros((n, n)); Ks = np.zeros((n, n)) if parts else None
    Kc = np.zeros((n, n)) if parts else None
    x = X.ravel().copy()
    for k in range(n):
        xp = x.copy(); xp[k] += hd
        xm = x.copy(); xm[k] -= hd
        ep = mdl.evaluate(xp.reshape(-1, 2)); em = mdl.evaluate(xm.reshape(-1, 2))
        K[:, k] = (ep['grad'] - em['grad']).ravel() / (2 * hd)
        if parts:
            Ks[:, k] = (ep['gs'] - em['gs']).ravel() / (2 * hd)
            Kc[:, k] = (ep['gc'] - em['gc']).ravel() / (2 * hd)
    asym = np.abs(K - K.T).max() / np.abs(K).max()
    K = 0.5 * (K + K.T)
    if parts:
        Ks = 0.5 * (Ks + Ks.T); Kc = 0.5 * (Kc + Kc.T)
    return K, Ks, Kc, asym


def translation_basis(N):
    T = np.zeros((2 * N, 2))
    T[0::2, 0] = 1; T[1::2, 1] = 1
    return T / np.sqrt(N)


def eig_modes(K, N):
    """Eigen-decomposition of K/m with the 2 translations projected out."""
    T = translation_basis(N)
    P = np.eye(2 * N) - T @ T.T
    lam, vec = np.linalg.eigh(P @ (K / M) @ P)
    ov = (T.T @ vec)**2
    keep = ov.sum(0) < 0.5
    # drop exactly two modes (the translations)
    drop = np.argsort(-ov.sum(0))[:2]
    keep = np.ones(len(lam), bool); keep[drop] = False
    return lam[keep], vec[:, keep]


def describe_mode(mdl, v):
    """Rows, tangential/normal content, x-wavenumber of an eigenvector."""
    V = v.reshape(mdl.ny, mdl.nx, 2)
    rowamp = (V**2).sum((1, 2))
    tang = (V[..., 0]**2).sum() / (V**2).sum()
    spec = (np.abs(np.fft.fft(V, axis=1))**2).sum((0, 2))
    nx = mdl.nx
    fold = np.array([spec[k] + (spec[nx - k] if 0 < k < nx - k else 0) for k in range(nx // 2 + 1)])
    kdom = int(np.argmax(fold))
    top = np.argsort(-rowamp)[:4]
    # rows given by signed distance (in dx) of row centre to nearest interface
    yint = np.array([mdl.L[1] / 4, 3 * mdl.L[1] / 4])
    def rlabel(j):
        y = (j + 0.5) * DX
        k = np.argmin(np.abs(y - yint))
        s = (y - yint[k]) / DX * (1 if k == 0 else -1)   # +: inside band (c=1)
        return '%+.1f' % s
    frac_top2 = rowamp[top[:2]].sum() / rowamp.sum()
    kind = 'tang' if tang > 0.5 else 'norm'
    pattern = ''
    if kdom == nx // 2:
        pattern = 'alternating(pairing)'
    elif kdom == 0:
        pattern = 'k=0 rigid-row ' + ('sliding' if tang > 0.5 else 'normal')
    else:
        pattern = 'k dx=%.2f' % (2 * np.pi * kdom / nx)
    txt = '%s %.0f%% %s, rows(d/dx) %s (%.0f%% in top2), n=%d/%d' % (
        kind, 100 * max(tang, 1 - tang), pattern,
        ','.join(rlabel(t) for t in top[:4]), 100 * frac_top2, kdom, nx)
    # relative sign of tangential motion of the two strongest rows (at dominant k)
    return txt, dict(rowamp=rowamp, tang=tang, kdom=kdom, spec=fold)


def analyze(mdl, parts=False, verbose=True):
    t0 = time.time()
    Xeq, delta, F0, F, rinfo = row_equilibrium(mdl)
    K, Ks, Kc, asym = hessian(mdl, Xeq, parts=parts)
    lam, vec = eig_modes(K, mdl.N)
    lmin = lam[0]
    rate = np.sqrt(-lmin) if lmin < 0 else 0.0
    nneg = int((lam < -1e-6 * np.abs(lam).max()).sum())
    desc, info = describe_mode(mdl, vec[:, 0])
    res = dict(name=mdl.name, kernel='%s/%s' % (mdl.kf.label(), mdl.ks.label()),
               Lx=mdl.nx, cs=mdl.cs, pb=mdl.pb, lmin=lmin, rate=rate, nneg=nneg,
               efold=(1 / rate if rate > 0 else np.inf), tac=mdl.kf.h / mdl.cs,
               desc=desc, omega_max=np.sqrt(lam[-1]), asym=asym,
               rowF0=F0, rowF=F, delta=delta, rinfo=rinfo, lam=lam, vec=vec, info=info,
               time=time.time() - t0)
    if parts:
        v = vec[:, 0]
        res['vKsv'] = v @ Ks @ v / M
        res['vKcv'] = v @ Kc @ v / M
        ls, vs = eig_modes(Ks, mdl.N)
        lc, vc = eig_modes(Kc, mdl.N)
        res['Ks_min'] = ls[0]; res['Kc_min'] = lc[0]
        res['Ks_desc'] = describe_mode(mdl, vs[:, 0])[0]
        res['Ks_nneg'] = int((ls < -1e-6 * np.abs(lam).max()).sum())
        res['Kc_nneg'] = int((lc < -1e-6 * np.abs(lam).max()).sum())
        # Rayleigh quotient of K_c on the eigenvectors of K_s that are negative
        neg = ls < 0
        res['Kc_on_Ks_neg'] = np.einsum('ik,ij,jk->k', vs[:, neg], Kc / M, vs[:, neg]) if neg.any() else np.array([])
        res['Ks_neg_vals'] = ls[neg]
    return res


# ----------------------------------------------------------------------------- full minimisation
def full_minimisation(mdl, Xstart, noise=1e-3, maxiter=3000, seed=0):
    rng = np.random.default_rng(seed)
    X = Xstart + noise * DX * rng.standard_normal(Xstart.shape)
    E0 = mdl.evaluate(Xstart, grad=False, rebuild=True)['E']

    def fg(x):
        ev = mdl.evaluate(x.reshape(-1, 2), rebuild=True)
        return ev['E'], ev['grad'].ravel()
    r = so.minimize(fg, X.ravel(), jac=True, method='L-BFGS-B',
                    options=dict(maxiter=maxiter, maxfun=maxiter * 2, ftol=1e-16, gtol=1e-14))
    Xf = r.x.reshape(-1, 2)
    ev = mdl.evaluate(Xf, grad=False, rebuild=True)
    disp = Xf - Xstart; disp -= mdl.L * np.round(disp / mdl.L)
    disp -= disp.mean(0)
    i, j = build_pairs(Xf, mdl.L, mdl.cut)
    _, rr = pair_geom(Xf, mdl.L, i, j)
    return dict(E0=E0, E=ev['E'], Es0=mdl.evaluate(Xstart, grad=False, rebuild=True)['Es'],
                Es=ev['Es'], Ec=ev['Ec'], maxdisp=np.sqrt((disp**2).sum(-1)).max() / DX,
                rmin=rr.min() / DX, nit=r.nit, msg=r.message, X=Xf,
                rho_range=(ev['rho'].min(), ev['rho'].max()))


# ----------------------------------------------------------------------------- Verlet
def verlet(mdl, X0, nsteps=3000, vel=0.05, seed=0, every=100):
    rng = np.random.default_rng(seed)
    dt = 0.25 * mdl.kf.h / mdl.cs
    X = X0.copy()
    v = vel * rng.standard_normal(X.shape)
    v -= v.mean(0)
    ev = mdl.evaluate(X, rebuild=True)
    a = -ev['grad'] / M
    hist = []
    for s in range(nsteps + 1):
        if s % every == 0:
            KE = 0.5 * M * (v**2).sum()
            hist.append((s * dt, ev['Es'], ev['Ec'], KE, ev['E'] + KE))
        v += 0.5 * dt * a
        X += dt * v
        X -= mdl.L * np.floor(X / mdl.L)
        ev = mdl.evaluate(X, rebuild=True)
        a = -ev['grad'] / M
        v += 0.5 * dt * a
    return np.array(hist), dt


# ----------------------------------------------------------------------------- driver
def variants(quick=False):
    sh = SIGMA / (1.5 * DX)   # sigma/h for hdx 1.5
    V = []
    V.append(Model(name='baseline'))
    V.append(Model(cs=100.0, name='baseline'))
    if not quick:
        V.append(Model(nx=24, name='baseline'))
        V.append(Model(nx=14, kf=('quintic', 2.0), name='baseline'))
        V.append(Model(nx=14, kf=('quintic', 2.0), cs=100., name='baseline'))
    for f in ([0.5, 1, 2, 5, 10] if not quick else [1, 5]):
        V.append(Model(pb=f * sh, name='pb=%gs/h' % f))
    V.append(Model(pb=2 * sh, cs=100.0, name='pb=2s/h'))
    V.append(Model(vmode='rho', name='V=m/rho'))
    V.append(Model(vmode='rho', cs=100.0, name='V=m/rho'))
    for ks, nx in ((('wendland', 1.5), 12), (('wendland', 2.0), 12), (('quintic', 2.0), 14)):
        V.append(Model(nx=nx, ks=ks, name='Es-kernel'))
    if not quick:  # the background pressures that hold the interface rows, and combinations
        for f in (8, 12, 15):
            V.append(Model(pb=f * sh, name='pb=%gs/h' % f))
        for f in (4, 6, 8):
            V.append(Model(pb=f * sh, cs=100.0, name='pb=%gs/h' % f))
        V.append(Model(vmode='rho', pb=10 * sh, name='V=m/rho+pb10'))
        V.append(Model(nx=14, ks=('quintic', 2.0), pb=5 * sh, name='EsQ2+pb5'))
    return V


def print_table(rows):
    print('\n%-12s %-9s %3s %5s %7s %-7s %10s %9s %9s %8s %5s %-6s %s' % (
        'variant', 'kern f/s', 'Lx', 'c_s', 'pb', 'state', 'lam_min', 'rate', 'e-fold', 'h/c_s', 'nneg',
        'stable', 'dominant mode'))
    for r in rows:
        print('%-12s %-9s %3d %5.0f %7.1f %-7s %10.3e %9.3e %9.2e %8.1e %5d %-6s %s' % (
            r['name'], r['kernel'], r['Lx'], r['cs'], r['pb'], r['rinfo']['status'], r['lmin'], r['rate'], r['efold'],
            r['tac'], r['nneg'], 'yes' if r['rate'] == 0 else 'NO', r['desc']))


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else 'all'
    if what in ('selftest', 'all', 'table'):
        print('== self test (central FD of energy vs analytic gradient)')
        worst, _ = selftest()
        print('  worst relative error %.2e' % worst)
    if what in ('table', 'all'):
        rows = []
        for mdl in variants(quick='quick' in sys.argv):
            r = analyze(mdl, parts=(mdl.name == 'baseline' and mdl.nx == 12))
            rows.append(r)
            print('  done %-10s %s Lx=%d cs=%g pb=%.1f  rate=%.3e  (%.0fs, Hessian asym %.1e, '
                  'row-eq residual %.1e of %.1e, omega_max %.3e)' % (
                      r['name'], r['kernel'], r['Lx'], r['cs'], r['pb'], r['rate'], r['time'],
                      r['asym'], np.abs(r['rowF']).max(), np.abs(r['rowF0']).max(), r['omega_max']))
            ri = r['rinfo']
            print('     row problem: %s; downhill row-min shift %.3f dx, E %.4e -> %.4e, Es -> %.4e' % (
                ri['status'], ri['shift_rowmin'], ri['E_lat'], ri['E_rowmin'], ri['Es_rowmin']))
            if 'vKsv' in r:
                print('     decomposition of the most unstable mode: v.Ks.v/m=%.3e  v.Kc.v/m=%.3e' % (
                    r['vKsv'], r['vKcv']))
                print('     K_s alone: min eig %.3e (%d negative) mode: %s' % (
                    r['Ks_min'], r['Ks_nneg'], r['Ks_desc']))
                print('     K_c alone: min eig %.3e (%d negative)' % (r['Kc_min'], r['Kc_nneg']))
                if len(r['Kc_on_Ks_neg']):
                    q = r['Kc_on_Ks_neg']
                    print('     Kc Rayleigh quotient on negative Ks modes: min %.3e max %.3e '
                          '(Ks eigs %.3e..%.3e)' % (q.min(), q.max(), r['Ks_neg_vals'].min(),
                                                    r['Ks_neg_vals'].max()))
        print_table(rows)
        print('\n== the bulk lattice alone (no interface: every colour 0), Q1.5, Lx = 12, c_s = 20')
        for f in (0, 10, 15):
            mdl = Model(pb=f * SIGMA / (1.5 * DX))
            mdl.c[:] = 0.0
            K, _, _, _ = hessian(mdl, mdl.X0)
            lam, vec = eig_modes(K, mdl.N)
            print('  pb = %g s/h: lam_min %.3e, rate %.3e, mode %s' % (
                f, lam[0], np.sqrt(max(-lam[0], 0.0)), describe_mode(mdl, vec[:, 0])[0]))


if __name__ == '__main__':
    main()
