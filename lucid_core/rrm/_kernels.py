"""Compiled kernels of the per-slot RRM validator (paper Sec. III-A, Alg. 1).

Everything here works on plain float64/int64 arrays so numba compiles one specialisation and
caches it on disk (``cache=True``). The public, documented API lives in ``association.py``,
``power.py``, ``bandwidth.py`` and ``oracle.py``; they call these kernels.

Units: gains ``G[i, b]`` = |h_{i,b}|^2 (linear), rates bit/s, bandwidth Hz, PSDs and noise W/Hz.

Status codes returned by the kernels: ``OK`` (feasible), ``BURST`` (rho(TS) >= 1, interference
burst), ``CAP`` (rho(TS) < 1 but some rho*_i > rho_max, power-cap violation), ``UNREACH`` (some
robot's rate needs an SINR beyond float64 even alone on its best link with the whole band: no
finite PSD reaches it, whatever the association; see ``unreachable``).

Totality: for every finite input of the documented domain (gains >= 0, every robot with a link
>= MIN_USABLE_GAIN, rates, bandwidth, caps and noise finite and > 0) the kernels return a status;
overflows become inf/NaN, which every test below treats as "not feasible" (comparisons are
written ``not (x > 0)`` so NaN fails them), never an index or a division by zero.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# error_model="numpy": a float division by zero gives inf/NaN as IEEE 754 says, as in numpy; numba's
# default ("python") raises ZeroDivisionError instead, which made an underflowed PSD (a denormal
# noise PSD times a tiny SINR) abort the whole slot. Every test below is written so that inf/NaN
# reads as "not feasible" (see the module docstring).

LN2 = math.log(2.0)
OK = 0
BURST = 1
CAP = 2
UNREACH = 3

# 2**1000 ~ 1e301: a rate that needs more spectral efficiency than this cannot be met at any
# finite PSD in float64; the power step reports it as a power-cap violation (infinite demand).
_EXP_MAX = 1000.0


# ----------------------------------------------------------------------------- reachability
@njit(cache=True, error_model="numpy")
def unreachable(G, R, W, N0):
    """True when some robot's rate is out of float64 reach: even alone on its strongest link with
    the whole band W, the SINR it needs, 2^(R_i / W) - 1, exceeds 2^_EXP_MAX, or the PSD that
    SINR needs, tau_i N0 / max_b |h_{i,b}|^2, overflows. Bandwidth splits only shrink beta_i and
    interference only adds to N0, so no association, split or power vector can help: the slot is
    infeasible (diagnosis ``rate_unreachable``). O(I B); checked before any search."""
    n_users, n_bs = G.shape
    for i in range(n_users):
        e = R[i] / W
        if not (e <= _EXP_MAX):
            return True
        g = 0.0
        for b in range(n_bs):
            if G[i, b] > g:
                g = G[i, b]
        if not math.isfinite(math.expm1(e * LN2) * (N0 / g)):
            return True
    return False


# ----------------------------------------------------------------------------------- power
@njit(cache=True, error_model="numpy")
def power_step(G, R, assoc, beta, N0, rho_max, M, rho):
    """Least PSD vector rho* = (I - TS)^-1 T n for a fixed association and bandwidth (eq. 6).

    Fills ``rho`` (W/Hz) and returns OK / BURST / CAP. ``M`` is an I x I workspace.

    I - TS is a Z-matrix; it is a nonsingular M-matrix (equivalently rho(TS) < 1) exactly when
    Gaussian elimination without pivoting meets only positive pivots. So the spectral-radius
    test costs nothing beyond the solve, and elimination without pivoting is stable here.
    """
    n_users = G.shape[0]
    for i in range(n_users):
        b = assoc[i]
        e = R[i] / beta[i]
        if e > _EXP_MAX:
            for j in range(n_users):
                rho[j] = np.inf
            return CAP
        t = math.expm1(e * LN2) / G[i, b]  # T_ii = tau_i / |h_{i,b_i}|^2
        for j in range(n_users):
            if j == i:
                M[i, j] = 1.0
            elif assoc[j] == b:
                M[i, j] = 0.0  # users of the same BS do not interfere (eq. 2)
            else:
                M[i, j] = -t * G[j, b]
        rho[i] = t * N0
    for k in range(n_users):
        p = M[k, k]
        if not (p > 0.0):
            return BURST
        inv = 1.0 / p
        for r in range(k + 1, n_users):
            f = M[r, k] * inv
            if f != 0.0:
                for c in range(k + 1, n_users):
                    M[r, c] -= f * M[k, c]
                rho[r] -= f * rho[k]
    for k in range(n_users - 1, -1, -1):
        s = rho[k]
        for c in range(k + 1, n_users):
            s -= M[k, c] * rho[c]
        rho[k] = s / M[k, k]
    status = OK
    for i in range(n_users):
        if not (rho[i] > 0.0) or not math.isfinite(rho[i]):
            return BURST
        if rho[i] > rho_max:
            status = CAP
    return status


# ------------------------------------------------------------------------------- bandwidth
@njit(cache=True, error_model="numpy")
def alloc_bs(members, n, q, R, W, beta, u_ws, lnk):
    """Split W Hz among users ``members[:n]`` of one BS minimising sum_i q_i (2^(R_i/beta_i) - 1).

    Closed form of eq. (optimal_beta): beta_i = R_i ln2 / (2 W0(sqrt(mu R_i ln2 / q_i) / 2)),
    with the multiplier mu chosen so that sum_i beta_i = W exactly. x_i = 2 W0(.) solves
    x^2 e^x = mu R_i ln2 / q_i; we compute u = ln x by Newton on e^u + 2u = ln(mu R_i ln2 / q_i)
    (convex and increasing, so Newton converges from any start) and find s = ln mu by Newton on
    h(s) = sum_i beta_i(s) - W, which is convex and decreasing in s, so Newton converges
    globally too (faster than the bisection the paper names; same root).
    """
    if n == 0:
        return
    if n == 1:
        beta[members[0]] = W
        return
    s = 0.0
    for k in range(n):
        i = members[k]
        c = R[i] * LN2
        lnk[k] = math.log(c / q[i])
        x = c * n / W  # equal split as the starting point
        u_ws[i] = math.log(x)
        s += x + 2.0 * math.log(x) - lnk[k]
    s /= n
    for _ in range(100):
        h = -W
        dh = 0.0
        for k in range(n):
            i = members[k]
            y = s + lnk[k]
            u = u_ws[i]
            for _ in range(60):
                eu = math.exp(u)
                du = (eu + 2.0 * u - y) / (eu + 2.0)
                u -= du
                if abs(du) <= 1e-14 * (1.0 + abs(u)):
                    break
            u_ws[i] = u
            x = math.exp(u)
            bk = R[i] * LN2 / x
            beta[i] = bk
            h += bk
            dh -= bk / (x + 2.0)
        if abs(h) <= 1e-13 * W:
            break
        s -= h / dh
    tot = 0.0
    for k in range(n):
        tot += beta[members[k]]
    f = W / tot  # exact budget: the last Newton residual is ~1e-13 relative
    for k in range(n):
        beta[members[k]] *= f


@njit(cache=True, error_model="numpy")
def group(assoc, n_bs, members, start, count):
    """Users of each BS: ``members[start[b]:start[b] + count[b]]``."""
    for b in range(n_bs):
        count[b] = 0
    for i in range(assoc.shape[0]):
        count[assoc[i]] += 1
    acc = 0
    for b in range(n_bs):
        start[b] = acc
        acc += count[b]
    fill = np.zeros(n_bs, np.int64)
    for i in range(assoc.shape[0]):
        b = assoc[i]
        members[start[b] + fill[b]] = i
        fill[b] += 1


@njit(cache=True, error_model="numpy")
def equal_split(assoc, n_bs, W, beta):
    """Equal per-BS bandwidth initialisation of Alg. 1: beta_i = W / (users of b_i)."""
    cnt = np.zeros(n_bs, np.int64)
    for i in range(assoc.shape[0]):
        cnt[assoc[i]] += 1
    for i in range(assoc.shape[0]):
        beta[i] = W / cnt[assoc[i]]


@njit(cache=True, error_model="numpy")
def interference(G, assoc, p, N0, itot):
    """itot[b] = sum over users j not served by b of p_j |h_{j,b}|^2 + N0 (W/Hz), eq. (2)."""
    n_bs = G.shape[1]
    for b in range(n_bs):
        itot[b] = N0
    for j in range(G.shape[0]):
        bj = assoc[j]
        for b in range(n_bs):
            if b != bj:
                itot[b] += p[j] * G[j, b]


@njit(cache=True, error_model="numpy")
def noise_limited_ok(bmin, assoc, W):
    """Necessary condition: with no interference and every PSD at rho_max, each BS's users need
    at least bmin[i, b] = R_i / log2(1 + rho_max |h_{i,b}|^2 / N0) Hz; their sum must fit in W."""
    n_bs = bmin.shape[1]
    need = np.zeros(n_bs)
    for i in range(assoc.shape[0]):
        need[assoc[i]] += bmin[i, assoc[i]]
    for b in range(n_bs):
        if need[b] > W:
            return False
    return True


@njit(cache=True, error_model="numpy")
def _measure(status, rho, rho_max):
    if status == BURST:
        return np.inf
    m = 0.0
    for i in range(rho.shape[0]):
        m = max(m, rho[i] / rho_max)
    return m


@njit(cache=True, error_model="numpy")
def alternate(G, R, W, N0, rho_max, assoc, beta, rho, M, max_iter, tol):
    """Alternate the power step and the Lambert-W bandwidth step for a fixed association.

    Starts from ``beta`` (Hz). Each round computes the interference from the current PSDs
    (capped at rho_max; all at rho_max after an interference burst, when no finite PSD exists),
    re-splits every BS's bandwidth with eq. (optimal_beta) and re-solves the least PSD vector.
    Stops when the PSD vector settles (max relative change <= tol) or, while infeasible, when
    the worst normalised demand max_i rho*_i / rho_max stops improving.

    On return ``beta``/``rho`` hold the lowest-sum-PSD feasible pair met (status OK) or the last
    pair tried (status BURST or CAP: the allocation the diagnosis is made on).
    """
    n_users, n_bs = G.shape
    members = np.empty(n_users, np.int64)
    start = np.empty(n_bs, np.int64)
    count = np.empty(n_bs, np.int64)
    group(assoc, n_bs, members, start, count)
    q = np.empty(n_users)
    p = np.empty(n_users)
    itot = np.empty(n_bs)
    u_ws = np.empty(n_users)
    lnk = np.empty(n_users)
    best_beta = np.empty(n_users)
    best_rho = np.empty(n_users)
    prev = np.empty(n_users)
    st = power_step(G, R, assoc, beta, N0, rho_max, M, rho)
    best_sum = np.inf
    if st == OK:
        best_sum = rho.sum()
        best_beta[:] = beta
        best_rho[:] = rho
    best_meas = _measure(st, rho, rho_max)
    stall = 0
    for _ in range(max_iter):
        for j in range(n_users):
            p[j] = rho_max if st == BURST else min(rho[j], rho_max)
        interference(G, assoc, p, N0, itot)
        for i in range(n_users):
            q[i] = itot[assoc[i]] / G[i, assoc[i]]
        for b in range(n_bs):
            alloc_bs(members[start[b]:], count[b], q, R, W, beta, u_ws, lnk)
        prev_ok = st == OK
        prev[:] = rho
        st = power_step(G, R, assoc, beta, N0, rho_max, M, rho)
        if st == OK:
            s = rho.sum()
            if s < best_sum:
                best_sum = s
                best_beta[:] = beta
                best_rho[:] = rho
            if prev_ok:
                ch = 0.0
                for i in range(n_users):
                    ch = max(ch, abs(rho[i] - prev[i]) / rho[i])
                if ch <= tol:
                    break
        else:
            if best_sum < np.inf:
                break  # left the feasible region again: keep the best feasible pair
            meas = _measure(st, rho, rho_max)
            if meas < best_meas * (1.0 - 1e-3):
                best_meas = meas
                stall = 0
            else:
                stall += 1
                if stall >= 3:
                    break
    if best_sum < np.inf:
        beta[:] = best_beta
        rho[:] = best_rho
        return OK
    return st


# ------------------------------------------------------------------------ seeds and search
@njit(cache=True, error_model="numpy")
def _xorshift(state):
    state ^= (state << 13) & 0xFFFFFFFF
    state ^= state >> 17
    state ^= (state << 5) & 0xFFFFFFFF
    return state


@njit(cache=True, error_model="numpy")
def check_seed(G, R, W, N0, rho_max, bmin, assoc, beta, rho, M, paper, max_alt, tol):
    """Judge one seed association: RrmCheck after equal per-BS bandwidth (Alg. 1 line 2); in
    the alternating method, a seed that fails is re-tried with alternating bandwidth/power
    steps before it is declared infeasible (unless the noise-limited bound already rules it
    out). Returns the status; beta/rho hold the allocation judged."""
    n_bs = G.shape[1]
    equal_split(assoc, n_bs, W, beta)
    st = power_step(G, R, assoc, beta, N0, rho_max, M, rho)
    if st == OK or paper:
        return st
    if not noise_limited_ok(bmin, assoc, W):
        return st
    equal_split(assoc, n_bs, W, beta)
    return alternate(G, R, W, N0, rho_max, assoc, beta, rho, M, max_alt, tol)


@njit(cache=True, error_model="numpy")
def min_bandwidth(G, R, N0, rho_max):
    """bmin[i, b] (Hz): least bandwidth for R_i at rho_max with no interference (inf if g=0)."""
    n_users, n_bs = G.shape
    bmin = np.empty((n_users, n_bs))
    for i in range(n_users):
        for b in range(n_bs):
            # log1p: for a link so weak that 1 + snr rounds to 1, log2(1 + snr) would be 0
            se = math.log1p(rho_max * G[i, b] / N0) / LN2
            bmin[i, b] = R[i] / se if se > 0.0 else np.inf
    return bmin


@njit(cache=True, error_model="numpy")
def _cost(q_i, R_i, beta_i):
    e = R_i / beta_i
    if e > _EXP_MAX:
        return np.inf
    return q_i * math.expm1(e * LN2)



@njit(cache=True, error_model="numpy")
def radius_estimate(G, R, assoc, beta, iters):
    """Rough rho(TS) by power iteration on TS + I (the shift avoids the oscillation of the
    block structure of TS); O(I B) per iteration, used only to rank infeasible allocations."""
    n_users, n_bs = G.shape
    t = np.empty(n_users)
    for i in range(n_users):
        e = R[i] / beta[i]
        if e > _EXP_MAX:
            return np.inf
        t[i] = math.expm1(e * LN2) / G[i, assoc[i]]
    v = np.ones(n_users) / n_users
    w = np.empty(n_users)
    tot = np.empty(n_bs)
    lam = 0.0
    for _ in range(iters):
        interference(G, assoc, v, 0.0, tot)
        sv = 0.0
        sw = 0.0
        for i in range(n_users):
            w[i] = t[i] * tot[assoc[i]]
            sv += v[i]
            sw += w[i]
        lam = sw / sv
        for i in range(n_users):
            v[i] = (w[i] + v[i]) / (sw + sv)
    return lam


@njit(cache=True, error_model="numpy")
def infeasibility(G, R, assoc, beta, rho, rho_max, st):
    """Scalar rank of an infeasible allocation (lower is closer to feasible): max_i rho*_i /
    rho_max (>= 1) for a power-cap violation, 1e12 * (1 + rho(TS)) for an interference burst."""
    if st == BURST:
        return 1e12 * (1.0 + radius_estimate(G, R, assoc, beta, 12))
    return _measure(st, rho, rho_max)


@njit(cache=True, error_model="numpy")
def _resplit_two(G, R, W, N0, a, t_a, beta, t_beta, p, b1, b2, members, q, u_ws, lnk, itot_new):
    """t_beta = beta re-split at BSs b1, b2 for association t_a, interference from PSDs p.
    Returns the change of F (sum of q (2^(R/beta) - 1)) over the users of b1, b2."""
    n_users = G.shape[0]
    interference(G, a, p, N0, itot_new)
    df = 0.0
    for bb in (b1, b2):
        for j in range(n_users):
            if a[j] == bb:
                df -= _cost(itot_new[bb] / G[j, bb], R[j], beta[j])
    interference(G, t_a, p, N0, itot_new)
    t_beta[:] = beta
    for bb in (b1, b2):
        n = 0
        for j in range(n_users):
            if t_a[j] == bb:
                members[n] = j
                q[j] = itot_new[bb] / G[j, bb]
                n += 1
        alloc_bs(members, n, q, R, W, t_beta, u_ws, lnk)
        for k2 in range(n):
            j = members[k2]
            df += _cost(q[j], R[j], t_beta[j])
    return df


@njit(cache=True, error_model="numpy")
def _move_order(G, a, score):
    """One sweep of one-user reassignments, most promising first (largest gain ratio of the
    new over the current link; the paper leaves the order open). Unusable moves score inf."""
    n_users, n_bs = G.shape
    for idx in range(n_users * n_bs):
        i = idx // n_bs
        b2 = idx % n_bs
        if b2 == a[i] or G[i, b2] <= 0.0:
            score[idx] = np.inf
        else:
            score[idx] = -G[i, b2] / G[i, a[i]]
    return np.argsort(score)


@njit(cache=True, error_model="numpy")
def _repair(G, R, W, N0, rho_max, bmin, a, beta, rho, cur_st, cur_key, l_max, max_alt, tol, M,
            members, q, u_ws, lnk, itot, t_a, t_beta, t_rho, p, score):
    """Repair search (beyond the paper): steepest-descent one-user moves on the infeasibility
    rank from (a, beta, rho) until an allocation is feasible. Returns (found, moves used)."""
    n_users, n_bs = G.shape
    updates = 0
    found = False
    # Steepest descent: each round evaluates every move (within the L_max budget) and
    # takes the one that lowers the rank most; a feasible move ends the repair.
    while updates < l_max and not found:
        order = _move_order(G, a, score)
        for j in range(n_users):
            p[j] = rho_max if cur_st == BURST else min(rho[j], rho_max)
        best_key = cur_key
        best_i = -1
        best_b = -1
        for oi in range(n_users * n_bs):
            idx = order[oi]
            if score[idx] == np.inf or updates >= l_max:
                break
            i = idx // n_bs
            b2 = idx % n_bs
            b1 = a[i]
            updates += 1
            t_a[:] = a
            t_a[i] = b2
            _resplit_two(G, R, W, N0, a, t_a, beta, t_beta, p, b1, b2, members, q, u_ws,
                         lnk, itot)
            st = power_step(G, R, t_a, t_beta, N0, rho_max, M, t_rho)
            key = 0.0 if st == OK else infeasibility(G, R, t_a, t_beta, t_rho, rho_max, st)
            if key < best_key:
                best_key = key
                best_i = i
                best_b = b2
                if st == OK:
                    break
        if best_i < 0:
            break
        b1 = a[best_i]
        t_a[:] = a
        t_a[best_i] = best_b
        _resplit_two(G, R, W, N0, a, t_a, beta, t_beta, p, b1, best_b, members, q, u_ws,
                     lnk, itot)
        cur_st = power_step(G, R, t_a, t_beta, N0, rho_max, M, t_rho)
        a[:] = t_a
        beta[:] = t_beta
        rho[:] = t_rho
        cur_key = best_key
        found = cur_st == OK
    if not found:
        # Last try on the least-infeasible association reached: alternate from its split.
        if noise_limited_ok(bmin, a, W):
            found = alternate(G, R, W, N0, rho_max, a, beta, rho, M, max_alt, tol) == OK
    return found, updates


@njit(cache=True, error_model="numpy")
def _unreach_answer(G, R, W, strongest):
    """(UNREACH, strongest-link association, its equal split, PSDs all inf)."""
    n_users = G.shape[0]
    a = strongest.copy()
    beta = np.empty(n_users)
    equal_split(a, G.shape[1], W, beta)
    rho = np.full(n_users, np.inf)
    return UNREACH, a, beta, rho


@njit(cache=True, error_model="numpy")
def solve_kernel(G, R, W, rho_max, N0, k_init, l_max, seed, paper, max_alt, tol):
    """Alg. 1: seeds, local search of one-user reassignments, (alternating) final allocation.

    ``paper``: exactly Alg. 1 (seeds judged on the equal split, moves accepted when feasible
    and F(A) decreases). Otherwise the alternating variant: failing seeds get alternating
    bandwidth/power steps; if every seed still fails, a repair search applies the same moves to
    the least-infeasible seed, accepting those that lower its infeasibility, until an allocation
    is feasible; moves are accepted on the exact sum PSD of the re-solved power vector; the final
    association is settled by alternation.

    Every user must have at least one usable link (gain > 0); the caller checks this.
    Returns (status, assoc, beta, rho): the feasible allocation found, or, when the search finds
    none, the strongest-link seed's judged allocation (the recorded diagnosis).
    """
    n_users, n_bs = G.shape
    M = np.empty((n_users, n_users))
    n_usable = np.zeros(n_users, np.int64)
    strongest = np.zeros(n_users, np.int64)
    for i in range(n_users):
        for b in range(n_bs):
            if G[i, b] > 0.0:
                n_usable[i] += 1
            if G[i, b] > G[i, strongest[i]]:
                strongest[i] = b
    if unreachable(G, R, W, N0):
        return _unreach_answer(G, R, W, strongest)
    bmin = min_bandwidth(G, R, N0, rho_max)

    a = np.empty(n_users, np.int64)
    beta = np.empty(n_users)
    rho = np.empty(n_users)
    best_a = np.empty(n_users, np.int64)
    best_beta = np.empty(n_users)
    best_rho = np.empty(n_users)
    diag_a = np.empty(n_users, np.int64)
    diag_beta = np.empty(n_users)
    diag_rho = np.empty(n_users)
    diag_st = OK
    best_obj = np.inf
    bad_key = np.inf
    bad_st = OK
    state = (seed & 0xFFFFFFFF) * 69069 + 12345
    state &= 0xFFFFFFFF
    if state == 0:
        state = 1
    # Alternating method only (beyond the paper): B consolidation seeds, every robot on BS b
    # (its strongest BS where b is unusable). Users of one BS never interfere (eq. 2), so these
    # are the interference-free associations; random restarts reach them with chance B^(1-I),
    # yet against the exhaustive oracle they are the optimum whenever cross-cell interference
    # bursts every split association.
    n_seeds = k_init + 1 if paper else k_init + 1 + n_bs
    for k in range(n_seeds):
        if k == 0:
            a[:] = strongest
        elif k > k_init:
            for i in range(n_users):
                a[i] = k - k_init - 1 if G[i, k - k_init - 1] > 0.0 else strongest[i]
        else:
            for i in range(n_users):
                state = _xorshift(state)
                r = state % n_usable[i]  # r-th usable BS of user i
                for b in range(n_bs):
                    if G[i, b] > 0.0:
                        if r == 0:
                            a[i] = b
                            break
                        r -= 1
        st = check_seed(G, R, W, N0, rho_max, bmin, a, beta, rho, M, paper, max_alt, tol)
        if k == 0:
            diag_st = st
            diag_a[:] = a
            diag_beta[:] = beta
            diag_rho[:] = rho
        if st == OK:
            obj = rho.sum()
            if obj < best_obj:
                best_obj = obj
                best_a[:] = a
                best_beta[:] = beta
                best_rho[:] = rho
        elif best_obj == np.inf and not paper:
            key = infeasibility(G, R, a, beta, rho, rho_max, st)
            if key < bad_key:
                bad_key = key
                bad_st = st
                best_a[:] = a
                best_beta[:] = beta
                best_rho[:] = rho

    itot = np.empty(n_bs)
    q = np.empty(n_users)
    u_ws = np.empty(n_users)
    lnk = np.empty(n_users)
    members = np.empty(n_users, np.int64)
    t_beta = np.empty(n_users)
    t_rho = np.empty(n_users)
    t_a = np.empty(n_users, np.int64)
    p = np.empty(n_users)
    score = np.empty(n_users * n_bs)

    if best_obj == np.inf:
        if paper or n_bs == 1:
            return diag_st, diag_a, diag_beta, diag_rho
        # Repair (beyond the paper): start from the strongest-link seed, then from the
        # least-infeasible seed, sharing one budget of L_max moves.
        found = False
        used = 0
        for start_k in range(2):
            if start_k == 0:
                a[:] = diag_a
                beta[:] = diag_beta
                rho[:] = diag_rho
                cur_st = diag_st
                cur_key = infeasibility(G, R, a, beta, rho, rho_max, cur_st)
            else:
                if not (bad_key < np.inf):
                    break  # no seed had a finite rank: best_a was never filled
                a[:] = best_a
                beta[:] = best_beta
                rho[:] = best_rho
                cur_st = bad_st
                cur_key = bad_key
            found, n_used = _repair(G, R, W, N0, rho_max, bmin, a, beta, rho, cur_st, cur_key,
                                    l_max - used, max_alt, tol, M, members, q, u_ws, lnk, itot,
                                    t_a, t_beta, t_rho, p, score)
            used += n_used
            if found or used >= l_max:
                break
        if not found:
            return diag_st, diag_a, diag_beta, diag_rho
    else:
        a[:] = best_a
        beta[:] = best_beta
        rho[:] = best_rho

    # Local search (Alg. 1 lines 5-12) from the current feasible allocation.
    updates = 0
    cur = rho.sum()
    while updates < l_max and n_bs > 1:
        order = _move_order(G, a, score)
        accepted = False
        for oi in range(n_users * n_bs):
            idx = order[oi]
            if score[idx] == np.inf or updates >= l_max:
                break
            i = idx // n_bs
            b2 = idx % n_bs
            b1 = a[i]
            if b2 == b1:
                continue
            updates += 1
            t_a[:] = a
            t_a[i] = b2
            # q from the current PSDs (feasible, so already <= rho_max).
            df = _resplit_two(G, R, W, N0, a, t_a, beta, t_beta, rho, b1, b2, members, q,
                              u_ws, lnk, itot)
            if paper and not (df < -1e-12 * cur):
                continue  # F(A_new) >= F(A): the paper's acceptance test fails already
            st = power_step(G, R, t_a, t_beta, N0, rho_max, M, t_rho)
            if st != OK:
                continue
            new = t_rho.sum()
            if paper or new < cur * (1.0 - 1e-12):
                a[:] = t_a
                beta[:] = t_beta
                rho[:] = t_rho
                cur = new
                accepted = True
        if not accepted:
            break
    if not paper:
        alternate(G, R, W, N0, rho_max, a, beta, rho, M, max_alt, tol)
    return OK, a, beta, rho


@njit(cache=True, error_model="numpy")
def oracle_kernel(G, R, W, rho_max, N0, max_alt, tol):
    """Exhaustive search over every association (B^I of them) with the same alternating
    bandwidth/power steps as the local search, started from the equal per-BS split.

    Associations that the noise-limited bound rules out, or whose interference-free optimum
    (a lower bound on their sum PSD) cannot beat the best found, are skipped: both are proofs,
    so the answer is the exhaustive minimum. Returns (status, assoc, beta, rho) like
    ``solve_kernel``; when nothing is feasible, the strongest-link association judged exactly
    as the local search judges its first seed (so both report the same diagnosis).
    """
    n_users, n_bs = G.shape
    if unreachable(G, R, W, N0):
        strongest = np.zeros(n_users, np.int64)
        for i in range(n_users):
            for b in range(n_bs):
                if G[i, b] > G[i, strongest[i]]:
                    strongest[i] = b
        return _unreach_answer(G, R, W, strongest)
    M = np.empty((n_users, n_users))
    bmin = min_bandwidth(G, R, N0, rho_max)
    a = np.zeros(n_users, np.int64)
    beta = np.empty(n_users)
    rho = np.empty(n_users)
    best_a = np.empty(n_users, np.int64)
    best_beta = np.empty(n_users)
    best_rho = np.empty(n_users)
    best_obj = np.inf
    members = np.empty(n_users, np.int64)
    start = np.empty(n_bs, np.int64)
    count = np.empty(n_bs, np.int64)
    q0 = np.empty(n_users)
    u_ws = np.empty(n_users)
    lnk = np.empty(n_users)
    lb_beta = np.empty(n_users)
    total = n_bs**n_users
    for code in range(total):
        c = code
        usable = True
        for i in range(n_users):
            a[i] = c % n_bs
            c //= n_bs
            if not (G[i, a[i]] > 0.0):
                usable = False
        if not usable or not noise_limited_ok(bmin, a, W):
            continue
        if best_obj < np.inf:
            group(a, n_bs, members, start, count)
            for i in range(n_users):
                q0[i] = N0 / G[i, a[i]]
            lb = 0.0
            for b in range(n_bs):
                alloc_bs(members[start[b]:], count[b], q0, R, W, lb_beta, u_ws, lnk)
            for i in range(n_users):
                lb += _cost(q0[i], R[i], lb_beta[i])
            if lb >= best_obj:
                continue
        equal_split(a, n_bs, W, beta)
        st = alternate(G, R, W, N0, rho_max, a, beta, rho, M, max_alt, tol)
        if st == OK:
            obj = rho.sum()
            if obj < best_obj:
                best_obj = obj
                best_a[:] = a
                best_beta[:] = beta
                best_rho[:] = rho
    if best_obj < np.inf:
        return OK, best_a, best_beta, best_rho
    for i in range(n_users):
        s = 0
        for b in range(n_bs):
            if G[i, b] > G[i, s]:
                s = b
        a[i] = s
    st = check_seed(G, R, W, N0, rho_max, bmin, a, beta, rho, M, False, max_alt, tol)
    return st, a, beta, rho
