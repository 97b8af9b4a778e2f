"""How the container carrier's estimated coefficients (ships/container.toml) were derived.

Plain Python 3, no packages: `python3 docs/container_estimate.py` prints every number that
docs/container.md quotes. Sources: Clarke, Gedling & Hine (1982) for the linear
maneuvering derivatives; Lamb's spheroid added mass; Hoerner's 2-D cross-flow drag;
Holtrop & Mennen (1982) and Holtrop (1984) for resistance, wake and thrust deduction;
the Wageningen B-series polynomials of Oosterveld & van Oossanen (1975); ITTC-78 for the
twin-screw wake scaling.
"""
import math

RHO, G = 1025.0, 9.81

# Wageningen B-series open-water polynomials (Oosterveld & van Oossanen 1975), as
# (coefficient, power of J, of P/D, of AE/A0, of Z).
KT = [(0.00880496,0,0,0,0),(-0.204554,1,0,0,0),(0.166351,0,1,0,0),(0.158114,0,2,0,0),
(-0.147581,2,0,1,0),(-0.481497,1,1,1,0),(0.415437,0,2,1,0),(0.0144043,0,0,0,1),
(-0.0530054,2,0,0,1),(0.0143481,0,1,0,1),(0.0606826,1,1,0,1),(-0.0125894,0,0,1,1),
(0.0109689,1,0,1,1),(-0.133698,0,3,0,0),(0.00638407,0,6,0,0),(-0.00132718,2,6,0,0),
(0.168496,3,0,1,0),(-0.0507214,0,0,2,0),(0.0854559,2,0,2,0),(-0.0504475,3,0,2,0),
(0.010465,1,6,2,0),(-0.00648272,2,6,2,0),(-0.00841728,0,3,0,1),(0.0168424,1,3,0,1),
(-0.00102296,3,3,0,1),(-0.0317791,0,3,1,1),(0.018604,1,0,2,1),(-0.00410798,0,2,2,1),
(-0.000606848,0,0,0,2),(-0.0049819,1,0,0,2),(0.0025983,2,0,0,2),(-0.000560528,3,0,0,2),
(-0.00163652,1,2,0,2),(-0.000328787,1,6,0,2),(0.000116502,2,6,0,2),(0.000690904,0,0,1,2),
(0.00421749,0,3,1,2),(0.0000565229,3,6,1,2),(-0.00146564,0,3,2,2)]
KQ = [(0.00379368,0,0,0,0),(0.00886523,2,0,0,0),(-0.032241,1,1,0,0),(0.00344778,0,2,0,0),
(-0.0408811,0,1,1,0),(-0.108009,1,1,1,0),(-0.0885381,2,1,1,0),(0.188561,0,2,1,0),
(-0.00370871,1,0,0,1),(0.00513696,0,1,0,1),(0.0209449,1,1,0,1),(0.00474319,2,1,0,1),
(-0.00723408,2,0,1,1),(0.00438388,1,1,1,1),(-0.0269403,0,2,1,1),(0.0558082,3,0,1,0),
(0.0161886,0,3,1,0),(0.00318086,1,3,1,0),(0.015896,0,0,2,0),(0.0471729,1,0,2,0),
(0.0196283,3,0,2,0),(-0.0502782,0,1,2,0),(-0.030055,3,1,2,0),(0.0417122,2,2,2,0),
(-0.0397722,0,3,2,0),(-0.00350024,0,6,2,0),(-0.0106854,3,0,0,1),(0.00110903,3,3,0,1),
(-0.000313912,0,6,0,1),(0.0035985,3,0,1,1),(-0.00142121,0,6,1,1),(-0.00383637,1,0,2,1),
(0.0126803,0,2,2,1),(-0.00318278,2,3,2,1),(0.00334268,0,6,2,1),(-0.00183491,1,1,0,2),
(0.000112451,3,2,0,2),(-0.0000297228,3,6,0,2),(0.000269551,1,0,1,2),(0.00083265,2,0,1,2),
(0.00155334,0,2,1,2),(0.000302683,0,6,1,2),(-0.0001843,0,0,2,2),(-0.000425399,0,3,2,2),
(0.0000869243,3,3,2,2),(-0.0004659,0,6,2,2),(0.0000554194,1,6,2,2)]
def poly(terms, J, PD, AE, Z):
    return sum(c * J**s * PD**t * AE**u * Z**v for c, s, t, u, v in terms)
def kt(J, PD=1.2, AE=0.86, Z=5): return poly(KT, J, PD, AE, Z)
def kq(J, PD=1.2, AE=0.86, Z=5): return poly(KQ, J, PD, AE, Z)


# Holtrop & Mennen (1982), Holtrop (1984): resistance components at ship scale.
def cf_ittc(re):
    return 0.075 / (math.log10(re) - 2.0) ** 2

class HM:
    def __init__(s, L, B, T, vol, Cm, Cwp, lcb_pct, Abt, hb, At, S_app, k2, Cstern=0.0):
        s.L, s.B, s.T, s.vol, s.Cm, s.Cwp, s.lcb = L, B, T, vol, Cm, Cwp, lcb_pct
        s.Abt, s.hb, s.At, s.S_app, s.k2 = Abt, hb, At, S_app, k2
        s.Cb = vol / (L * B * T)
        s.Cp = s.Cb / Cm
        Cp, lcb = s.Cp, lcb_pct
        s.LR = L * (1 - Cp + 0.06 * Cp * lcb / (4 * Cp - 1))
        TL = T / L
        c12 = TL ** 0.2228446 if TL > 0.05 else 48.20 * (TL - 0.02) ** 2.078 + 0.479948
        c13 = 1 + 0.003 * Cstern
        s.k1 = c13 * (0.93 + c12 * (B / L) ** 0.92497 * (0.95 - Cp) ** -0.521448
                      * (1 - Cp + 0.0225 * lcb) ** 0.6906)
        s.S = (L * (2 * T + B) * math.sqrt(Cm) * (0.453 + 0.4425 * s.Cb - 0.2862 * Cm
               - 0.003467 * B / T + 0.3696 * Cwp) + 2.38 * Abt / s.Cb)
        BL = B / L
        c7 = 0.229577 * BL ** 0.33333 if BL < 0.11 else (BL if BL < 0.25 else 0.5 - 0.0625 / BL)
        s.iE = 1 + 89 * math.exp(-(L / B) ** 0.80856 * (1 - Cwp) ** 0.30484
                                 * (1 - Cp - 0.0225 * lcb) ** 0.6367 * (s.LR / B) ** 0.34574
                                 * (100 * vol / L ** 3) ** 0.16302)
        s.c1 = 2223105 * c7 ** 3.78613 * (T / B) ** 1.07961 * (90 - s.iE) ** -1.37565
        c3 = 0.56 * Abt ** 1.5 / (B * T * (0.31 * math.sqrt(Abt) + T - hb)) if Abt > 0 else 0.0
        s.c2 = math.exp(-1.89 * math.sqrt(c3))
        s.c5 = 1 - 0.8 * At / (B * T * Cm)
        c16 = 8.07981 * Cp - 13.8673 * Cp ** 2 + 6.984388 * Cp ** 3
        s.m1 = 0.0140407 * L / T - 1.75254 * vol ** (1 / 3) / L - 4.79323 * B / L - c16
        s.c15 = -1.69385 if L ** 3 / vol < 512 else (0.0 if L ** 3 / vol > 1726.91 else
                -1.69385 + (L / vol ** (1 / 3) - 8.0) / 2.36)
        s.lam = 1.446 * Cp - 0.03 * L / B if L / B < 12 else 1.446 * Cp - 0.36
        c4 = min(T / L, 0.04)
        s.CA = (0.006 * (L + 100) ** -0.16 - 0.00205
                + 0.003 * math.sqrt(L / 7.5) * s.Cb ** 4 * s.c2 * (0.04 - c4))

    def parts(s, V, cf, with_ca):
        """Resistance components in N at ship scale for speed V (m/s) with friction cf."""
        q = 0.5 * RHO * V * V
        Fn = V / math.sqrt(G * s.L)
        RF = q * s.S * cf
        Rapp = q * s.S_app * s.k2 * cf
        if Fn > 0:
            m2 = s.c15 * s.Cp ** 2 * math.exp(-0.1 * Fn ** -2)
            RW = s.c1 * s.c2 * s.c5 * s.vol * RHO * G * math.exp(s.m1 * Fn ** -0.9
                                                                + m2 * math.cos(s.lam * Fn ** -2))
        else:
            RW = 0.0
        RB = 0.0
        if s.Abt > 0 and V > 0:
            PB = 0.56 * math.sqrt(s.Abt) / (s.T - 1.5 * s.hb)
            Fni = V / math.sqrt(G * (s.T - s.hb - 0.25 * math.sqrt(s.Abt)) + 0.15 * V * V)
            RB = 0.11 * math.exp(-3 * PB ** -2) * Fni ** 3 * s.Abt ** 1.5 * RHO * G / (1 + Fni ** 2)
        RTR = 0.0
        if s.At > 0 and V > 0:
            FnT = V / math.sqrt(2 * G * s.At / (s.B + s.B * s.Cwp))
            c6 = 0.2 * (1 - 0.2 * FnT) if FnT < 5 else 0.0
            RTR = q * s.At * c6
        RA = q * (s.S + s.S_app) * s.CA if with_ca else 0.0
        return dict(RF=RF * s.k1, Rapp=Rapp, RW=RW, RB=RB, RTR=RTR, RA=RA)

KN = 1852.0 / 3600.0

class Hull:
    def __init__(s, L, B, T, Cb, kzz, LCB):
        s.L, s.B, s.T, s.Cb, s.kzz, s.LCB = L, B, T, Cb, kzz, LCB
        s.vol = Cb * L * B * T
        s.m = RHO * s.vol

TANK = Hull(290.0, 47.5, 0.5 * (16.196 + 15.964), 0.805, 66.36, 7.243)
CONT = Hull(273.0, 32.2, 12.2, 0.611, 61.88, -5.435)

def clarke(h):
    """Clarke, Gedling & Hine (1982), prime system (0.5 rho L^2 U etc.)."""
    TL, BL, BT, Cb = h.T / h.L, h.B / h.L, h.B / h.T, h.Cb
    S = math.pi * TL**2
    return dict(
        Yvd=-S * (1 + 0.16 * Cb * BT - 5.1 * BL**2),
        Yrd=-S * (0.67 * BL - 0.0033 * BT**2),
        Nvd=-S * (1.1 * BL - 0.041 * BT),
        Nrd=-S * (1 / 12 + 0.017 * Cb * BT - 0.33 * BL),
        Yv=-S * (1 + 0.4 * Cb * BT),
        Yr=-S * (-0.5 + 2.2 * BL - 0.08 * BT),
        Nv=-S * (0.5 + 2.4 * TL),
        Nr=-S * (0.25 + 0.039 * BT - 0.56 * BL),
    )

def to_bis(h, c):
    """Acceleration derivatives: prime (0.5 rho L^3, L^4, L^5) to bis (m, m L, m L^2)."""
    k = 0.5 * RHO * h.L**3 / h.m
    return dict(Yvd=c["Yvd"] * k, Yrd=c["Yrd"] * k, Nvd=c["Nvd"] * k, Nrd=c["Nrd"] * k)

def lamb_k1(h):
    """Lamb's longitudinal added-mass coefficient of a prolate spheroid with the
    hull's length and the diameter of equal area to the double body B x 2T."""
    a = h.L / 2
    b = math.sqrt(h.B * 2 * h.T) / 2
    e = math.sqrt(1 - (b / a) ** 2)
    alpha0 = 2 * (1 - e**2) / e**3 * (0.5 * math.log((1 + e) / (1 - e)) - e)
    return alpha0 / (2 - alpha0)

print("== geometry")
for n, h in (("tanker", TANK), ("container", CONT)):
    print(f"{n}: m = {h.m/1e6:.3f} kt, T/L {h.T/h.L:.5f} B/L {h.B/h.L:.5f} B/T {h.B/h.T:.4f}")

ct, cc = clarke(TANK), clarke(CONT)
bt, bc = to_bis(TANK, ct), to_bis(CONT, cc)
tank_if = dict(Xud=-0.0737, Xvr=0.6482, Xrr=0.0423, Xvv=-0.0261, Yvd=-0.781, Yrd=-0.0488,
               Nrd=-0.0394, Nvd=-0.0357)
print("== ideal fluid (bis): Clarke tanker, Clarke container, ratio, tanker x ratio")
est = {}
for k in ("Yvd", "Yrd", "Nvd", "Nrd"):
    r = bc[k] / bt[k]
    est[k] = tank_if[k] * r
    print(f"{k}: {bt[k]:.5f} {bc[k]:.5f} ratio {r:.4f} -> {est[k]:.4f}")
k1t, k1c = lamb_k1(TANK), lamb_k1(CONT)
est["Xud"] = tank_if["Xud"] * k1c / k1t
print(f"Xud: Lamb k1 {k1t:.4f} {k1c:.4f} ratio {k1c/k1t:.4f} -> {est['Xud']:.4f}")
# X_vr ~ m_y and X_rr ~ m_y x_a: scale with Y_vd and Y_rd.
est["Xvr"] = tank_if["Xvr"] * est["Yvd"] / tank_if["Yvd"]
est["Xrr"] = tank_if["Xrr"] * est["Yrd"] / tank_if["Yrd"]
print(f"Xvr -> {est['Xvr']:.4f}, Xrr -> {est['Xrr']:.4f}")

# Linear damping in the hull-lifting normalisation (rho/2) L T U (forces), (rho/2) L^2 T U
# (moments): prime (0.5 rho L^2 U) times L/T.
def lift_norm(h, c):
    return {k: c[k] * h.L / h.T for k in ("Yv", "Yr", "Nv", "Nr")}
lt, lc = lift_norm(TANK, ct), lift_norm(CONT, cc)
print("== linear damping (rho/2 L T U basis): tanker, container, ratio")
for k in lt:
    print(f"{k}: {lt[k]:.4f} {lc[k]:.4f} ratio {lc[k]/lt[k]:.4f}")
# X_vv: drift resistance, scale with Y_v.
est["Xvv"] = tank_if["Xvv"] * lc["Yv"] / lt["Yv"]
print(f"Xvv -> {est['Xvv']:.4f}")
tank_hl = dict(c=0.24, c_prime=0.5, d=1.0, d_prime=1.0, e=0.064, e_prime=0.1, k=0.4)
print("IF:", {k: round(v, 4) for k, v in est.items()})

# ---- hull lifting by scaling total linear derivatives in the Clarke ratio
# Lifting basis: forces on (rho/2) L T U, moments on (rho/2) L^2 T U; r' = r L / U.
def totals(h, ifl, hl):
    mm = 2 * h.Cb * h.B / h.L          # m / ((rho/2) L^2 T)
    return dict(
        Yv=-hl["c"],
        Yr=hl["c_prime"] * hl["k"] / 2 + ifl["Xud"] * mm,
        Nv=hl["e"] + (ifl["Yvd"] - ifl["Xud"]) * mm,
        Nr=-hl["e_prime"] * hl["k"] / 2 + ifl["Nvd"] * mm,
    )
tt = totals(TANK, tank_if, tank_hl)
print("== tanker model totals vs Clarke:", {k: (round(tt[k], 4), round(lt[k], 4), round(tt[k] / lt[k], 3)) for k in tt})
target = {k: lc[k] * tt[k] / lt[k] for k in tt}
mm = 2 * CONT.Cb * CONT.B / CONT.L
hl2 = dict(tank_hl)
hl2["c"] = -target["Yv"]
hl2["c_prime"] = (target["Yr"] - est["Xud"] * mm) * 2 / hl2["k"]
hl2["e"] = target["Nv"] - (est["Yvd"] - est["Xud"]) * mm
hl2["e_prime"] = -(target["Nr"] - est["Nvd"] * mm) * 2 / hl2["k"]
print("container targets", {k: round(v, 4) for k, v in target.items()})
print("hull lifting (totals scaled):", {k: round(v, 4) for k, v in hl2.items()})
print("check", {k: round(v, 4) for k, v in totals(CONT, est, hl2).items()})

# ---- propeller: B-series in the compact forms of Eqs. (41)-(44)
D, PD, AE, Z = 6.15, 1.2, 0.86, 5
def star(kx, J):
    return 8 * kx / (math.pi * (J * J + 0.49 * math.pi**2))
def bisect(f, a, b):
    fa = f(a)
    for _ in range(200):
        m = 0.5 * (a + b)
        if (f(m) > 0) == (fa > 0):
            a, fa = m, f(m)
        else:
            b = m
    return 0.5 * (a + b)
J0t = bisect(kt, 0.5, 1.5)
J0q = bisect(kq, 0.5, 1.6)
eps0t = math.atan(J0t / (0.7 * math.pi))
eps0q = math.atan(J0q / (0.7 * math.pi))
print(f"== propeller: zero thrust J {J0t:.4f} eps {math.degrees(eps0t):.2f}; zero torque J {J0q:.4f} eps {math.degrees(eps0q):.2f}")
ct0, cq0 = star(kt(0), 0), star(kq(0), 0)
print(f"bollard ahead C_T* {ct0:.4f}  10 C_Q* {10*cq0:.4f}")
# tanker reference (Table 3)
T_AT, T_BT, T_AQ, T_BQ = 0.099, 0.671, 0.0158, 0.0824
T_CT0, T_CQ0 = -0.833 + 1.020, (-1.171 + 1.378) / 10
def pitch_angle(pd):
    return math.atan(pd / (0.7 * math.pi))
phit, phic = pitch_angle(0.745), pitch_angle(PD)
# locked propeller (eps = 90 deg): blade normal force ~ AE/A0 sin(90 - phi); axial part cos phi,
# torque part sin phi.
lock_t = (AE * math.cos(phic) * math.cos(phic)) / (0.6 * math.cos(phit) * math.cos(phit))
lock_q = (AE * math.cos(phic) * math.sin(phic)) / (0.6 * math.cos(phit) * math.sin(phit))
BT_est, BQ_est = T_BT * lock_t, T_BQ * lock_q
AT_est, AQ_est = ct0 * T_AT / T_CT0, cq0 * T_AQ / T_CQ0
print(f"estimates: B_T {BT_est:.4f} (x{lock_t:.3f}), A_T {AT_est:.4f}, 10B_Q {10*BQ_est:.4f} (x{lock_q:.3f}), 10A_Q {10*AQ_est:.4f}")
def compromise(A_est, B_est, eps0):
    tau = math.tan(eps0) ** 2            # A/B so that the form vanishes at eps0
    B = math.sqrt(A_est / tau * B_est)   # geometric mean of the two estimates of B
    return tau * B, B
AT, BT = compromise(AT_est, BT_est, eps0t)
AQ, BQ = compromise(AQ_est, BQ_est, eps0q)
print(f"compact elsewhere: A_T {AT:.4f} B_T {BT:.4f} 10A_Q {10*AQ:.4f} 10B_Q {10*BQ:.4f}")
limit = eps0t
def elsewhere(A, B, e):
    c, s = math.cos(e), math.sin(e)
    return A * c * abs(c) - B * s * abs(s)
def fit_low(kx, A, B):
    """const + a cos + b sin on 0 <= eps <= limit through the elsewhere value at the limit."""
    vl = elsewhere(A, B, limit)
    cl, sl = math.cos(limit), math.sin(limit)
    pts = [limit * i / 60 for i in range(61)]
    # y - vl = a (cos - cl) + b (sin - sl)
    s11 = s12 = s22 = r1 = r2 = 0.0
    for e in pts:
        J = 0.7 * math.pi * math.tan(e)
        y = star(kx(J), J) - vl
        x1, x2 = math.cos(e) - cl, math.sin(e) - sl
        s11 += x1 * x1; s12 += x1 * x2; s22 += x2 * x2; r1 += x1 * y; r2 += x2 * y
    det = s11 * s22 - s12 * s12
    a = (r1 * s22 - s12 * r2) / det
    b = (s11 * r2 - s12 * r1) / det
    const = vl - a * cl - b * sl
    err = max(abs(const + a * math.cos(e) + b * math.sin(e)
                  - star(kx(0.7 * math.pi * math.tan(e)), 0.7 * math.pi * math.tan(e))) for e in pts)
    return const, a, b, err
CT = fit_low(kt, AT, BT)
CQ = fit_low(kq, AQ, BQ)
print(f"C_T* low: const {CT[0]:.4f} cos {CT[1]:.4f} sin {CT[2]:.4f} max err {CT[3]:.4f}; limit {math.degrees(limit):.2f} deg")
print(f"10C_Q* low: const {10*CQ[0]:.4f} cos {10*CQ[1]:.4f} sin {10*CQ[2]:.4f} max err {10*CQ[3]:.4f}")
R3 = lambda x: round(x, 3)
CTf = dict(lim=round(math.degrees(limit), 1), const=R3(CT[0]), cos=R3(CT[1]), sin=R3(CT[2]), A=R3(AT), B=R3(BT))
CQf = dict(lim=round(math.degrees(limit), 1), const=R3(10*CQ[0]), cos=R3(10*CQ[1]), sin=R3(10*CQ[2]), A=R3(10*AQ), B=R3(10*BQ))
print("rounded CT", CTf, "CQx10", CQf)
def compact(f, e, scale=1.0):
    if 0 <= e < math.radians(f["lim"]):
        return (f["const"] + f["cos"] * math.cos(e) + f["sin"] * math.sin(e)) / scale
    return elsewhere(f["A"], f["B"], e) / scale

# ---- turbine (tanker's parameters) and the ship self-propulsion point
TURB = dict(a=0.075, b=0.25, Af=2.5, Bf=1.0)
P_RATED, N_RATED = 29233.4e3, 136.0 / 60
Q_RATED = P_RATED / (2 * math.pi * N_RATED)
def steam_for(Qs, ns):
    a, b, Af, Bf = TURB["a"], TURB["b"], TURB["Af"], TURB["Bf"]
    k1, k2 = Af * (1 - ns) / (1 - a), Bf * ns / (1 - b)
    return (Qs + k1 * a + k2 * b) / (k1 + k2)
A0 = math.pi * D * D / 4
def prop(u, n, w):
    up, cp = (1 - w) * u, 0.7 * math.pi * n * D
    e = math.atan2(up, cp)
    q = 0.5 * RHO * A0 * (up * up + cp * cp)
    return compact(CTf, e) * q, compact(CQf, e, 10.0) * q * D
U0 = 16 * KN
n_s, n_m = 74.7 / 60, 85.8 / 60
ns = n_s / N_RATED
TARGET_POWER = 0.30                      # all shafts over one turbine's rating (the paper's count)
Qs_target = TARGET_POWER / (2 * ns)
w_s = bisect(lambda w: prop(U0, n_s, w)[1] / Q_RATED - Qs_target, 0.0, 0.6)
T_s, Q_s = prop(U0, n_s, w_s)
print(f"== ship SPP: Q* {Qs_target:.4f} -> steam {steam_for(Qs_target, ns):.4f}, w_s {w_s:.4f}, T {T_s/1e3:.1f} kN per propeller")
Lwl = 279.351
hm = HM(Lwl, CONT.B, CONT.T, CONT.vol, Cm=0.975, Cwp=0.72, lcb_pct=-1.5, Abt=0.0, hb=0.0,
        At=15.0, S_app=350.0, k2=2.8)
t_hm = 0.325 * hm.Cb - 0.1885 * D / math.sqrt(CONT.B * CONT.T)
NU_S, NU_M, SCALE = 1.1883e-6, 1.1386e-6, 34.0
def r_ship(V):
    return sum(hm.parts(V, cf_ittc(max(V, 1e-3) * Lwl / NU_S), True).values()) if V > 0 else 0.0
def r_model(V):
    Vm = V / math.sqrt(SCALE)
    return sum(hm.parts(V, cf_ittc(max(Vm, 1e-4) * Lwl / SCALE / NU_M), False).values()) if V > 0 else 0.0
cfs = cf_ittc(U0 * Lwl / NU_S)
cv = hm.k1 * cfs + hm.CA + (hm.k2 - hm.k1) * hm.S_app / (hm.S + hm.S_app) * cfs
w_hm = 0.3095 * hm.Cb + 10 * cv * hm.Cb - 0.23 * D / math.sqrt(CONT.B * CONT.T)
print(f"H-M: Cb_WL {hm.Cb:.4f} Cp {hm.Cp:.4f} 1+k1 {hm.k1:.4f} S {hm.S:.0f} CA {hm.CA*1e3:.4f}e-3; t {t_hm:.4f} w_ship {w_hm:.4f}")
t = round(t_hm, 3)
R_s = 2 * (1 - t) * T_s
f = R_s / r_ship(U0)
print(f"R_ship(16 kn) needed {R_s/1e3:.1f} kN, H-M {r_ship(U0)/1e3:.1f} kN, factor {f:.4f}; H-M model {r_model(U0)/1e3:.1f} kN")
R_m = f * r_model(U0)
w_m = bisect(lambda w: 2 * (1 - t) * prop(U0, n_m, w)[0] - R_m, 0.0, 0.6)
cfm = cf_ittc(U0 / math.sqrt(SCALE) * Lwl / SCALE / NU_M)
cvm = hm.k1 * cfm + (hm.k2 - hm.k1) * hm.S_app / (hm.S + hm.S_app) * cfm
w_m_ittc = t + 0.04 + (w_s - t - 0.04) * cvm / cv
print(f"model: R {R_m/1e3:.1f} kN -> w_m {w_m:.4f} (ITTC-78 twin-screw from w_s: {w_m_ittc:.4f})")

# ---- fit Eq. (38) to f x H-M, exactly through 16 kn
def fit_cubic(rfun, h):
    mg = h.m * G
    sq = math.sqrt(G * h.L)
    x0 = U0 / sq; y0 = rfun(U0) * f / mg
    basis = lambda x: (x, x * abs(x), x**3)
    b0 = basis(x0)
    # eliminate the linear coefficient: A = (y0 - B b0[1] - C b0[2]) / b0[0]
    rows = []
    for kn in range(2, 25):
        V = kn * KN
        x = V / sq
        y = rfun(V) * f / mg
        bx = basis(x)
        wgt = 1 / y                     # relative error
        rows.append(((bx[1] - bx[0] * b0[1] / b0[0]) * wgt, (bx[2] - bx[0] * b0[2] / b0[0]) * wgt,
                     (y - bx[0] * y0 / b0[0]) * wgt))
    s11 = sum(r[0] * r[0] for r in rows); s12 = sum(r[0] * r[1] for r in rows)
    s22 = sum(r[1] * r[1] for r in rows); r1 = sum(r[0] * r[2] for r in rows); r2 = sum(r[1] * r[2] for r in rows)
    det = s11 * s22 - s12 * s12
    Bc = (r1 * s22 - s12 * r2) / det; Cc = (s11 * r2 - s12 * r1) / det
    Ac = (y0 - Bc * b0[1] - Cc * b0[2]) / b0[0]
    worst = max(abs((Ac * (V / sq) + Bc * (V / sq)**2 + Cc * (V / sq)**3) * mg / (rfun(V) * f) - 1)
                for V in [k * KN for k in range(4, 25)])
    return Ac, Bc, Cc, worst
for name, rf in (("model", r_model), ("ship", r_ship)):
    Ac, Bc, Cc, worst = fit_cubic(rf, CONT)
    print(f"resistance.{name}: R_Tu {Ac:.5f} R_Tu|u| {Bc:.5f} R_Tuuu {Cc:.5f}  (worst rel. error 4-24 kn {worst:.3f})")

# ---- rudder wake: centreline wake at the rudder, scaled model -> ship as ITTC-78 twin screw
w_R_m = 0.30
w_R_s = t + 0.04 + (w_R_m - t - 0.04) * cv / cvm
print(f"== rudder wake: C_VS/C_VM {cv/cvm:.4f}; w_R model {w_R_m} -> ship {w_R_s:.4f}")
# rudder lift slopes (Whicker & Fehlner), per rad
wf = lambda ar: 1.8 * math.pi * ar / (math.sqrt(ar * ar + 4) + 1.8)
tank15 = 0.2401 / math.radians(15)
print(f"lift slope: tanker table at 15 deg {tank15:.3f}/rad; free rudder AR 1.734 {wf(1.734):.3f}; "
      f"hull-mirrored AR 3.468 x 1.25 {1.25*wf(3.468):.3f}; scale 3.6 -> {3.6*tank15:.3f}")
print(f"Hoerner 2-D C_D at B/2T: tanker {TANK.B/(2*TANK.T):.3f}, container {CONT.B/(2*CONT.T):.3f}")
