"""Space-time constraints of the CBS tree.

A vertex constraint forbids robot ``agent`` from node ``vertex`` at slot ``time``; an edge
constraint (``prev >= 0``) forbids the move ``prev -> vertex`` that arrives at ``time``. Type-I
(collision, swap, safe distance) and Type-II (wireless) conflicts all become these, which is how
wireless CBS keeps the core search unchanged (paper Sec. III-B).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Constraint:
    agent: int
    time: int
    vertex: int
    prev: int = -1
    source: str = "vertex"  # vertex | swap | distance | wireless


class AgentConstraints:
    """The constraints of one robot in a CT node, as hashed keys the low level tests in O(1).

    Keys: vertex ``t * N + v``; edge ``(t * N + v) * N + u`` for the move u -> v arriving at t.
    Immutable: ``with_constraint`` returns a new object (children share their parents' sets).
    """

    __slots__ = ("n", "vkeys", "ekeys", "t_last", "items")

    def __init__(self, n_nodes: int, items: tuple[Constraint, ...] = ()):
        self.n = n_nodes
        self.items = items
        self.vkeys = frozenset(c.time * n_nodes + c.vertex for c in items if c.prev < 0)
        self.ekeys = frozenset((c.time * n_nodes + c.vertex) * n_nodes + c.prev for c in items if c.prev >= 0)
        self.t_last = max((c.time for c in items), default=0)

    def with_constraint(self, c: Constraint) -> "AgentConstraints":
        return AgentConstraints(self.n, self.items + (c,))

    def with_constraints(self, cs: tuple[Constraint, ...]) -> "AgentConstraints":
        return AgentConstraints(self.n, self.items + tuple(cs))

    def last_time_at(self, v: int) -> int:
        """Latest slot with a vertex constraint on node ``v`` (-1 if none): a goal is final only after it."""
        return max((c.time for c in self.items if c.prev < 0 and c.vertex == v), default=-1)

    def __len__(self) -> int:
        return len(self.items)
