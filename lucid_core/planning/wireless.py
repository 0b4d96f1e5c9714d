"""``RrmSlotValidator``: the Type-II conflict test of wireless CBS/ECBS (paper Sec. III-B).

For each slot t of a collision-free candidate X, the robots' positions x_i^(t) give gains
h_{i,b}^(t) from a ``ChannelModel``; ``lucid_core.rrm.solve_slot`` (Alg. 1) decides whether a
feasible (A, B, P) exists. The earliest infeasible slot t*, its culprit i* and failure mode go back
to the planner. CT nodes share most slots, so verdicts are cached per slot by the tuple of
robot node ids.

Gains depend only on a robot's own position, so they are computed once per graph node.
A slot is first tried with a vectorised certificate over all new slots at once: the
strongest-link association with the equal per-BS bandwidth split (the first seed of Alg. 1) and
its least power vector rho* = (I - TS)^{-1} T n. If rho* > 0 componentwise and rho* <= rho_max
this is a feasible allocation, hence the slot is feasible (for a nonnegative TS, a positive
solution of (I - TS) rho = Tn with Tn > 0 implies spectral radius < 1). Only slots without a
certificate go to ``solve_slot``, which gives the verdict and the diagnosis.
"""

from __future__ import annotations

import numpy as np

from lucid_core.planning.types import WirelessFailure


class RrmSlotValidator:
    """WirelessValidator backed by ``lucid_core.rrm.solve_slot``.

    graph: ``NavGraph``; channel: ``ChannelModel``; rates_bps: R_i (bit/s), scalar or one per
    robot; rrm: ``RrmConfig`` (bandwidth_hz, rho_max, noise_psd, k_init, l_max, seed, method).
    """

    def __init__(self, graph, channel, rates_bps, rrm, *, certificate: bool = True,
                 node_gains: np.ndarray | None = None):
        self.graph = graph
        self.channel = channel
        self.rates = np.atleast_1d(np.asarray(rates_bps, dtype=np.float64))
        self.rrm = rrm
        self.certificate = certificate
        # [N, B]; pass node_gains (= channel.gains(graph.positions)) to share it between validators
        G = channel.gains(graph.positions) if node_gains is None else node_gains
        self.node_gains = np.ascontiguousarray(G, dtype=np.float64)
        self.cache: dict[tuple[int, ...], tuple[bool, str | None, int | None]] = {}
        self.slot_solves = 0      # solve_slot calls
        self.certified = 0        # slots settled by the certificate
        self.seed_solves = 0      # seed-only Alg. 1 calls (the second certificate)
        self.verdicts: dict[tuple[int, ...], bool] = {}  # infeasible slots whose diagnosis was not asked for
        self.validate_calls = 0
        self.last_failure: WirelessFailure | None = None  # the latest rejection (for a failed plan's diagnosis)

    # ------------------------------------------------------------------ helpers
    def rates_for(self, n_robots: int) -> np.ndarray:
        """R_i bit/s for ``n_robots`` robots (the scalar rate repeated, or the per-robot rates)."""
        if self.rates.size == 1:
            return np.full(n_robots, float(self.rates[0]))
        if self.rates.size != n_robots:
            from lucid_core.errors import LucidInputError

            raise LucidInputError("rates_bps", f"{self.rates.size} rates for {n_robots} robots")
        return self.rates

    def _solve(self, nodes: np.ndarray, rates: np.ndarray):
        from lucid_core.rrm import solve_slot

        c = self.rrm
        self.slot_solves += 1
        return solve_slot(self.node_gains[nodes], rates, bandwidth_hz=c.bandwidth_hz, rho_max=c.rho_max,
                          noise_psd=c.noise_psd, k_init=c.k_init, l_max=c.l_max, seed=c.seed,
                          method=c.method, validate=False)

    def certify(self, slots: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """bool [S]: True where the strongest-link equal-split allocation is feasible.

        slots: node ids [S, I]. Vectorised over slots (``rrm.least_power_batch``, one batched solve).
        """
        from lucid_core.rrm.power import least_power_batch

        c = self.rrm
        G = self.node_gains[slots]                            # [S, I, B]
        B = G.shape[2]
        a = G.argmax(axis=2)                                  # [S, I] serving BS
        load = (a[..., None] == np.arange(B)).sum(axis=1)     # [S, B] robots per BS
        beta = c.bandwidth_hz / np.take_along_axis(load, a, axis=1)  # [S, I] Hz, equal split
        rho = least_power_batch(G, rates, a, beta, c.noise_psd)  # [S, I], inf rows: no PSD
        return (rho <= c.rho_max * (1 - 1e-9)).all(axis=1)

    def _kernel_feasible(self, nodes: np.ndarray, rates: np.ndarray, k_init: int, l_max: int) -> bool:
        """Alg. 1's verdict (the compiled search of ``solve_slot``) without the diagnosis that an
        infeasible answer costs there (an eigen-decomposition)."""
        from lucid_core.rrm import _kernels as K
        from lucid_core.rrm.association import ALT_MAX_ITER, ALT_TOL, usable_gains

        c = self.rrm
        g = usable_gains(self.node_gains[nodes])
        if not (g > 0.0).any(axis=1).all():
            return False  # a robot without a usable link
        st = K.solve_kernel(g, np.ascontiguousarray(rates, np.float64), float(c.bandwidth_hz), float(c.rho_max),
                            float(c.noise_psd), int(k_init), int(l_max), int(c.seed), c.method == "paper",
                            ALT_MAX_ITER, ALT_TOL)[0]
        return st == K.OK

    def seeds_feasible(self, nodes: np.ndarray, rates: np.ndarray) -> bool:
        """Alg. 1's deterministic seeds only (strongest link and, for the alternating method, the
        per-BS consolidations; no random restarts, no local search). A feasible answer is a real
        allocation, and the full search evaluates the same seeds first, so its verdict is then
        feasible too: a second certificate, exact for the verdict, several times cheaper."""
        self.seed_solves += 1
        return self._kernel_feasible(nodes, rates, 0, 0)

    def feasible(self, nodes: np.ndarray, rates: np.ndarray) -> bool:
        """The verdict of ``check_slot`` (same cache), without computing a diagnosis for a new
        infeasible slot: what a search that only needs yes or no asks (``planning.reservation``)."""
        key = tuple(int(v) for v in nodes)
        hit = self.cache.get(key)
        if hit is not None:
            return hit[0]
        ok = self.verdicts.get(key)
        if ok is None:
            nodes = np.asarray(nodes)
            ok = (self.certificate and self.seeds_feasible(nodes, rates)) or \
                self._kernel_feasible(nodes, rates, self.rrm.k_init, self.rrm.l_max)
            self.slot_solves += 1
            if ok:
                self.cache[key] = (True, None, None)
            else:
                self.verdicts[key] = False
        return ok

    def feasible_slots(self, slots: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """bool [S]: the verdict of each slot [S, I]: one certificate over the slots not yet
        cached (a repeated slot once), then ``feasible`` for the rest (same cache)."""
        slots = np.asarray(slots)
        keys = [tuple(c) for c in slots.tolist()]
        todo: dict[tuple, int] = {}
        for t, k in enumerate(keys):
            if k not in self.cache:
                todo.setdefault(k, t)
        if todo:
            ts = list(todo.values())
            for t, ok in zip(ts, self.certify(slots[ts], rates).tolist()):
                if ok:
                    self.cache[keys[t]] = (True, None, None)
        return np.array([self.feasible(slots[t], rates) for t in range(len(keys))], dtype=bool)

    def check_slot(self, nodes: np.ndarray, rates: np.ndarray) -> tuple[bool, str | None, int | None]:
        """(feasible, failure mode, culprit) of one slot, cached by node ids."""
        key = tuple(int(v) for v in nodes)
        hit = self.cache.get(key)
        if hit is None and self.certificate and self.seeds_feasible(np.asarray(nodes), rates):
            hit = self.cache[key] = (True, None, None)
        if hit is None:
            r = self._solve(np.asarray(nodes), rates)
            hit = (True, None, None) if r.feasible else (False, r.diagnosis.mode, r.diagnosis.culprit)
            self.cache[key] = hit
        return hit

    def second_culprit(self, nodes: np.ndarray, rates: np.ndarray, culprit: int) -> int | None:
        """The next most involved robot: the culprit of the slot with i* left out, if still
        infeasible; else the robot most strongly coupled to i* (interference to/from it)."""
        keep = np.array([k for k in range(len(nodes)) if k != culprit])
        if keep.size == 0:
            return None
        r = self._solve(nodes[keep], rates[keep])
        if not r.feasible and r.diagnosis.culprit is not None:
            return int(keep[r.diagnosis.culprit])
        G = self.node_gains[nodes]
        a = G.argmax(axis=1)
        coup = G[:, a[culprit]] / G[culprit, a[culprit]] + G[culprit, a] / G[np.arange(len(nodes)), a]
        coup[culprit] = -np.inf
        return int(np.argmax(coup))

    # ------------------------------------------------------------------ protocol
    def validate(self, paths: list[list[int]]) -> WirelessFailure | None:
        """Earliest radio-infeasible slot of equal-length ``paths`` (node ids per slot), or None."""
        self.validate_calls += 1
        P = np.asarray(paths, dtype=np.int64)                 # [I, T]
        I, T = P.shape
        rates = self.rates_for(I)
        slots = P.T                                           # [T, I]
        keys = [tuple(row) for row in slots.tolist()]
        todo = [t for t, k in enumerate(keys) if k not in self.cache]
        if todo and self.certificate:
            # several slots often repeat inside one plan (robots parked at their goals)
            uniq: dict[tuple, int] = {}
            for t in todo:
                uniq.setdefault(keys[t], t)
            ts = list(uniq.values())
            cert = self.certify(slots[ts], rates)
            for t, ok in zip(ts, cert.tolist()):
                if ok:
                    self.cache[keys[t]] = (True, None, None)
                    self.certified += 1
        for t in range(T):
            feasible, mode, culprit = self.check_slot(slots[t], rates)
            if not feasible:
                self.last_failure = WirelessFailure(slot=t, culprit=int(culprit if culprit is not None else 0), mode=mode)
                return self.last_failure
        return None

    def explain_second(self, paths: list[list[int]], fail: WirelessFailure) -> int | None:
        """``second_culprit`` of a failure returned by ``validate`` (used by culprit-pair branching)."""
        P = np.asarray(paths, dtype=np.int64)
        return self.second_culprit(P[:, fail.slot], self.rates_for(P.shape[0]), fail.culprit)

    def failed_run(self, paths: list[list[int]], fail: WirelessFailure, max_len: int = 64) -> int:
        """Last slot t_end >= t* such that every slot in [t*, t_end] is radio-infeasible with the
        culprit at its t* node (the run the ``run`` branching forbids); at most ``max_len`` slots."""
        P = np.asarray(paths, dtype=np.int64)
        rates = self.rates_for(P.shape[0])
        t, a = fail.slot, fail.culprit
        v = P[a, t]
        end = t
        for s in range(t + 1, min(P.shape[1], t + max_len)):
            if P[a, s] != v or self.check_slot(P[:, s], rates)[0]:
                break
            end = s
        return end

    def allocate(self, paths: list[list[int]]) -> list:
        """Full Alg. 1 allocation ``RrmResult`` for every slot of an accepted plan (A, B, P)."""
        P = np.asarray(paths, dtype=np.int64)
        rates = self.rates_for(P.shape[0])
        memo: dict[tuple, object] = {}
        out = []
        for row in P.T:
            k = tuple(row.tolist())
            if k not in memo:
                memo[k] = self._solve(row, rates)
            out.append(memo[k])
        return out
