"""``UsdGeom.PointInstancer``: validation of its per-instance arrays and the instance transforms.

An instancer places prototype ``protoIndices[i]`` at ``positions[i]`` with ``orientations[i]`` and
``scales[i]``; ``invisibleIds``/``inactiveIds`` (through ``ComputeMaskAtTime``) hide instances.
``instance_transforms`` returns, per prototype index, the 4x4 row-vector transforms from the
prototype root's *parent* space to the instancer's local space (USD's own
``ComputeInstanceTransformsAtTime`` with the prototype root's xform included and the mask applied
by us, so that the masked ``protoIndices`` stay aligned with the transforms).

Bad input (arrays that disagree in length, a proto index out of range, a prototype that does not
exist, or one outside the instancer where USD requires it inside) raises ``LucidInputError``
naming the instancer: the scene cannot be converted faithfully, so we do not guess.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass
class InstancerExpansion:
    """``prototypes``: the prototype root prims in relationship order; ``transforms[k]``: float64
    [K_k, 4, 4] (row vectors, prototype-root-parent space -> instancer space) of the visible,
    active instances of prototype k; ``masked``: instances removed by invisibleIds/inactiveIds."""

    prototypes: list
    transforms: list[np.ndarray]
    masked: int
    total: int
    note: str = ""  # why nothing was expanded, when the arrays exist only as time samples


def _len(attr, time) -> int | None:
    if not attr or not attr.HasAuthoredValue():
        return None
    v = attr.Get(time)
    return None if v is None else len(v)


def instance_transforms(prim, time) -> InstancerExpansion:
    """Validate and evaluate the PointInstancer ``prim`` at ``time`` (a ``Usd.TimeCode``)."""
    from pxr import Sdf, UsdGeom

    pi = UsdGeom.PointInstancer(prim)
    where = str(prim.GetPath())
    targets = pi.GetPrototypesRel().GetForwardedTargets()
    stage = prim.GetStage()
    protos = []
    for t in targets:
        p = stage.GetPrimAtPath(t)
        if not p:
            raise LucidInputError("SRC", f"{where}: PointInstancer prototype {t} does not exist")
        # Why only inside scene-graph instances: a native instance's prototype is self-contained,
        # so an instancer inside one can only use prototypes inside the instance (USD maps the
        # targets into it); elsewhere the schema allows prototypes anywhere in the stage.
        if prim.IsInstanceProxy() and not Sdf.Path(t).HasPrefix(prim.GetPath()):
            raise LucidInputError("SRC", f"{where}: PointInstancer inside an instance targets prototype {t}, "
                                  "which is not a descendant of the instancer")
        protos.append(p)
    idx_attr = pi.GetProtoIndicesAttr()
    idx_v = idx_attr.Get(time)
    if idx_v is None and time.IsDefault() and idx_attr.GetNumTimeSamples() > 0:
        # a DCC export (Houdini writes frame 1 as a sample) read at the default time: say so
        return InstancerExpansion(protos, [np.zeros((0, 4, 4)) for _ in protos], 0, 0,
                                  note="protoIndices only time-sampled, nothing at the default time: set "
                                       "scene.time_code (earliest or a frame)")
    idx = np.asarray(idx_v if idx_v is not None else [], dtype=np.int64).reshape(-1)
    n = idx.size
    npos = _len(pi.GetPositionsAttr(), time)
    if n and npos is None:
        raise LucidInputError("SRC", f"{where}: PointInstancer has {n} protoIndices but no positions")
    lengths = {"positions": npos, "orientations": _len(pi.GetOrientationsAttr(), time),
               "scales": _len(pi.GetScalesAttr(), time), "ids": _len(pi.GetIdsAttr(), time)}
    of = prim.GetAttribute("orientationsf")
    if of:
        lengths["orientationsf"] = _len(of, time)
    bad = {k: v for k, v in lengths.items() if v is not None and v != n}
    if bad:
        k, v = next(iter(bad.items()))
        raise LucidInputError("SRC", f"{where}: PointInstancer arrays disagree in length: "
                              f"{n} protoIndices but {v} {k}")
    if n and (idx.min() < 0 or idx.max() >= len(protos)):
        bad_i = int(idx[(idx < 0) | (idx >= len(protos))][0])
        raise LucidInputError("SRC", f"{where}: PointInstancer proto index {bad_i} out of range "
                              f"[0, {len(protos)}) ({len(protos)} prototypes)")
    if n == 0:
        return InstancerExpansion(protos, [np.zeros((0, 4, 4)) for _ in protos], 0, 0)
    xf = pi.ComputeInstanceTransformsAtTime(time, time, UsdGeom.PointInstancer.IncludeProtoXform,
                                            UsdGeom.PointInstancer.IgnoreMask)
    M = np.asarray(xf, dtype=np.float64).reshape(-1, 4, 4)
    if M.shape[0] != n:
        raise LucidInputError("SRC", f"{where}: PointInstancer transforms could not be computed "
                              f"({M.shape[0]} of {n})")
    mask_v = pi.ComputeMaskAtTime(time)
    keep = np.ones(n, bool) if mask_v is None or len(mask_v) == 0 else np.asarray(mask_v, bool)
    if not np.all(np.isfinite(M[keep])):
        raise LucidInputError("SRC", f"{where}: PointInstancer has non-finite positions, orientations or scales")
    out = [M[keep & (idx == k)] for k in range(len(protos))]
    return InstancerExpansion(protos, out, int(n - keep.sum()), n)
