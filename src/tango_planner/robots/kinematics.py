"""Batched forward kinematics and translational TCP Jacobians of a serial chain (numpy).

The chain is extracted once from a (reduced) pinocchio model and then evaluated for whole batches
of configurations with vectorised numpy, without a Python loop per configuration.

Model
-----
Pinocchio composes ``T_i = T_{parent(i)} · M_i · X_i(q_i)`` with ``M_i`` the constant joint
placement and ``X_i`` the joint motion (rotation about, or translation along, a unit axis ``a_i``).
For every joint we pick a constant rotation ``R0_i`` with ``R0_i e_z = a_i``, so that
``X_i(q) = R0_i Z(q) R0_iᵀ`` with ``Z`` the motion about / along ``e_z``. In the rotated joint
frames ``F_i = T_i R0_i`` the chain becomes

    ``F_i = F_{i-1} · C_i · Z(q_i)``,   ``C_i = R0_{i-1}ᵀ M_i R0_i``   (constant),

and the TCP is ``p = F_k · t`` with ``t = R0_kᵀ p_tcp`` the TCP position in the last joint frame.
Locked joints are already folded into ``M_i`` and ``p_tcp`` by pinocchio's ``buildReducedModel``.
Column ``i`` of the translational Jacobian (world-aligned, as pinocchio's ``LOCAL_WORLD_ALIGNED``)
is ``z_i × (p − o_i)`` for a revolute joint and ``z_i`` for a prismatic one, with ``z_i`` the third
column of the rotation of ``F_i`` and ``o_i`` its origin.

Speed
-----
Rotations are kept as 3×3 nested lists whose entries are either ``(n,)`` arrays or Python floats
(constants). Entries of the constant matrices that are 0 or ±1 (axis-aligned URDF joints, after
snapping round-off below ``SNAP_TOL``) are skipped or copied, so a Panda-like chain with all
joints about local ``z`` and ±90° twists costs a few dozen vector operations per joint.
This sparsity analysis is done once: the pass is traced on symbolic values and compiled into
straight-line numpy code (about 110 array operations for the panda4 Jacobian, see
:attr:`SerialChainKinematics.sources`), with temporaries freed after their last use. Batches are
processed in chunks of ``chunk`` configurations to stay in cache; batches of at most
``SCALAR_MAX`` configurations run the same code row by row on numpy scalars (about 20 µs per
panda4 configuration instead of about 120 µs per call). Every element goes through the same
sequence of IEEE operations and numpy ufuncs whatever the batch size or chunking, so results do
not depend on how configurations are batched (the tests check bit equality).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError

__all__ = ["DEFAULT_CHUNK", "SCALAR_MAX", "SNAP_TOL", "ChainJoint", "SerialChainKinematics"]

FloatArray = NDArray[np.float64]
#: An entry of a batched vector/matrix: an ``(n,)`` array or a constant.
_Val = Any
#: Default number of configurations evaluated per numpy pass.
DEFAULT_CHUNK = 8192
#: Batches up to this size are evaluated row by row on numpy scalars (lower per-call overhead).
SCALAR_MAX = 4
#: Constant matrix entries within this distance of 0 or ±1 are snapped (round-off of ±π/2 rpy).
SNAP_TOL = 1e-14


def _snap(x: FloatArray) -> FloatArray:
    y = np.array(x, dtype=np.float64)
    y[np.abs(y) < SNAP_TOL] = 0.0
    y[np.abs(y - 1.0) < SNAP_TOL] = 1.0
    y[np.abs(y + 1.0) < SNAP_TOL] = -1.0
    return y


@dataclass(frozen=True)
class ChainJoint:
    """One joint of the folded chain ``F_i = F_{i-1} · C_i · Z(q_i)``.

    Attributes
    ----------
    name : str
        Joint name.
    kind : {"revolute", "prismatic"}
        Rotation about or translation along the local ``z`` axis of the rotated frame.
    rotation : ndarray of shape (3, 3)
        Rotation of ``C_i`` (snapped, read-only).
    translation : ndarray of shape (3,)
        Translation of ``C_i`` in m (snapped, read-only).
    q_index : int
        Column of this joint in the configuration vector.
    axis_frame : ndarray of shape (3, 3) or None
        ``R0_i``: the rotated frame is ``F_i = T_i R0_i`` with ``T_i`` the joint frame of the
        source model (``None`` = identity). Only needed to map points given in ``T_i``.
    """

    name: str
    kind: Literal["revolute", "prismatic"]
    rotation: FloatArray
    translation: FloatArray
    q_index: int
    axis_frame: FloatArray | None = None


# ---------------------------------------------------------------------------- sparse helpers
def _is_zero(v: _Val) -> bool:
    return isinstance(v, float) and v == 0.0


def _scale(coef: float, v: _Val) -> _Val:
    """``coef * v`` with shortcuts for 0 and ±1 (``coef`` is a constant)."""
    if coef == 0.0 or _is_zero(v):
        return 0.0
    if coef == 1.0:
        return v
    if coef == -1.0:
        return -v
    return coef * v


def _add(a: _Val, b: _Val) -> _Val:
    if _is_zero(a):
        return b
    if _is_zero(b):
        return a
    return a + b


def _sub(a: _Val, b: _Val) -> _Val:
    if _is_zero(b):
        return a
    if _is_zero(a):
        return -b
    return a - b


def _mul(a: _Val, b: _Val) -> _Val:
    if isinstance(a, float):
        return _scale(a, b)
    if isinstance(b, float):
        return _scale(b, a)
    return a * b


def _lin(coefs: Sequence[float], vals: Sequence[_Val]) -> _Val:
    """``Σ coefs[k] * vals[k]`` skipping zero terms."""
    out: _Val = 0.0
    for c, v in zip(coefs, vals, strict=True):
        out = _add(out, _scale(float(c), v))
    return out


# ---------------------------------------------------------------------------- code generation
class _Tracer:
    """Records the numpy operations of one chain pass as lines of Python source."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.negated: dict[str, _Sym] = {}  # name of -x -> x, so that -(-x) is x again

    def emit(self, expr: str) -> _Sym:
        name = f"t{len(self.lines)}"
        self.lines.append(f"    {name} = {expr}\n")
        return _Sym(name, self)


class _Sym:
    """A symbolic batched value (an ``(n,)`` array at run time); floats stay constants."""

    __slots__ = ("name", "tracer")

    def __init__(self, name: str, tracer: _Tracer) -> None:
        self.name = name
        self.tracer = tracer

    def _op(self, op: str, other: Any, reverse: bool = False) -> _Sym:
        a, b = (_fmt(other), self.name) if reverse else (self.name, _fmt(other))
        return self.tracer.emit(f"{a} {op} {b}")

    def __add__(self, other: Any) -> _Sym:
        return self._op("+", other)

    def __radd__(self, other: Any) -> _Sym:
        return self._op("+", other, reverse=True)

    def __sub__(self, other: Any) -> _Sym:
        return self._op("-", other)

    def __rsub__(self, other: Any) -> _Sym:
        return self._op("-", other, reverse=True)

    def __mul__(self, other: Any) -> _Sym:
        return self._op("*", other)

    def __rmul__(self, other: Any) -> _Sym:
        return self._op("*", other, reverse=True)

    def __neg__(self) -> _Sym:
        if self.name in self.tracer.negated:
            return self.tracer.negated[self.name]
        out = self.tracer.emit(f"-{self.name}")
        self.tracer.negated[out.name] = self
        return out


def _with_dels(lines: list[str], result: str) -> str:
    """Insert ``del`` after the last use of each temporary (keeps the working set in cache)."""
    last: dict[str, int] = {}
    for i, line in enumerate(lines):
        for name in _TEMP.findall(line.split("=", 1)[1]):
            last[name] = i
    keep = set(_TEMP.findall(result))
    dead: dict[int, list[str]] = {}
    for i, line in enumerate(lines):
        name = line.split("=", 1)[0].strip()
        if name not in keep:
            dead.setdefault(last.get(name, i), []).append(name)
    out = []
    for i, line in enumerate(lines):
        out.append(line)
        if i in dead:
            out.append(f"    del {', '.join(sorted(dead[i]))}\n")
    return "".join(out)


_TEMP = re.compile(r"\bt\d+\b")


def _fmt(v: Any) -> str:
    if isinstance(v, _Sym):
        return v.name
    return f"({float(v)!r})"


def _fmt_nested(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt_nested(x) for x in v) + "]"
    return _fmt(v)


class SerialChainKinematics:
    """Batched TCP position and translational Jacobian of a serial revolute/prismatic chain.

    Implements the :class:`~tango_planner.robots.robot.Kinematics` protocol with ``n_task = 3``.
    Build it with :meth:`from_pinocchio` from a (reduced) pinocchio model, or directly from the
    folded chain.

    Parameters
    ----------
    joints : sequence of ChainJoint
        The chain from the base to the TCP's parent joint, in kinematic order.
    tcp_translation : array_like of shape (3,)
        TCP position in the rotated frame of the last joint, in m.
    chunk : int
        Configurations per numpy pass (≥ 1).

    Raises
    ------
    ConfigError
        Empty chain, bad shapes, ``q_index`` not a permutation of ``0..dof-1`` or ``chunk < 1``.
    """

    def __init__(
        self,
        joints: Sequence[ChainJoint],
        tcp_translation: FloatArray,
        *,
        chunk: int = DEFAULT_CHUNK,
    ) -> None:
        if not joints:
            raise ConfigError("a serial chain needs at least one joint, got none")
        if chunk < 1:
            raise ConfigError(f"chunk must be >= 1, got {chunk}")
        idx = sorted(j.q_index for j in joints)
        if idx != list(range(len(joints))):
            raise ConfigError(
                f"joint q_index values must be a permutation of 0..{len(joints) - 1}, got {idx}"
            )
        for j in joints:
            if np.shape(j.rotation) != (3, 3) or np.shape(j.translation) != (3,):
                raise ConfigError(f"joint {j.name!r}: rotation must be (3, 3) and translation (3,)")
            if j.kind not in ("revolute", "prismatic"):
                raise ConfigError(
                    f"joint {j.name!r}: kind must be revolute or prismatic, got {j.kind!r}"
                )
        t = np.asarray(tcp_translation, dtype=np.float64)
        if t.shape != (3,):
            raise ConfigError(f"tcp_translation must have shape (3,), got {t.shape}")
        self.joints: tuple[ChainJoint, ...] = tuple(joints)
        self.tcp_translation = _snap(t)
        self.tcp_translation.setflags(write=False)
        self.chunk = int(chunk)
        self._dof = len(joints)
        # plain-float copies of the constants for the hot loop
        self._consts = [
            (j.kind == "revolute", j.rotation.tolist(), j.translation.tolist(), j.q_index)
            for j in self.joints
        ]
        self._t = self.tcp_translation.tolist()
        #: generated source of each pass (for inspection and debugging)
        self.sources: dict[str, str] = {}
        self._prog_tcp = self._compile("tcp")
        self._prog_jac = self._compile("jacobian")
        self._prog_frames = self._compile("frames")

    def _compile(self, mode: str) -> Callable[[Any], Any]:
        """Generate and compile the straight-line numpy code of one pass (``mode``)."""
        tracer = _Tracer()
        qrows = [_Sym(f"q[{i}]", tracer) for i in range(self._dof)]

        def trig(v: _Val) -> tuple[_Val, _Val]:
            return tracer.emit(f"np.cos({_fmt(v)})"), tracer.emit(f"np.sin({_fmt(v)})")

        frames: list[tuple[list[list[_Val]], list[_Val]]] = []
        tcp, cols = self._forward(
            qrows, trig, need_jacobian=(mode == "jacobian"),
            frames_out=frames if mode == "frames" else None,
        )
        if mode == "frames":
            result = "[" + ", ".join(
                f"({_fmt_nested(rot)}, {_fmt_nested(org)})" for rot, org in frames
            ) + "]"
        else:
            result = f"({_fmt_nested(tcp)}, {_fmt_nested(cols)})"
        source = "def _pass(q, np):\n" + _with_dels(tracer.lines, result) + f"    return {result}\n"
        namespace: dict[str, Any] = {}
        # the source is generated above from numeric constants only (no user strings)
        exec(compile(source, f"<chain {mode}>", "exec"), namespace)
        fn = namespace["_pass"]
        self.sources[mode] = source
        return lambda q: fn(q, np)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_pinocchio(
        cls, model: Any, tcp_frame: str, *, chunk: int = DEFAULT_CHUNK
    ) -> SerialChainKinematics:
        """Extract the folded chain from a pinocchio model (locked joints already reduced away).

        Parameters
        ----------
        model : pinocchio.Model
            Every joint of the model must be a one-DoF revolute or prismatic joint (any axis) on
            the path from the base to ``tcp_frame``.
        tcp_frame : str
            Name of a frame of ``model``.
        chunk : int
            Configurations per numpy pass.

        Returns
        -------
        SerialChainKinematics

        Raises
        ------
        ConfigError
            Unknown frame; a joint of an unsupported type (continuous, spherical, free-flyer,
            helical, ...); a joint that does not move the TCP frame (lock it).
        """
        if not model.existFrame(tcp_frame):
            names = [f.name for f in model.frames]
            raise ConfigError(
                f"unknown TCP frame {tcp_frame!r}; the model has {len(names)} frames: "
                + ", ".join(names)
            )
        frame = model.frames[model.getFrameId(tcp_frame)]
        joints: list[ChainJoint] = []
        r0_prev = np.eye(3)
        for i in _tcp_chain(model, int(frame.parentJoint), tcp_frame):
            joints.append(_chain_joint(model, i, r0_prev))
            assert joints[-1].axis_frame is not None
            r0_prev = joints[-1].axis_frame
        tcp = r0_prev.T @ frame.placement.translation
        return cls(joints, tcp, chunk=chunk)

    # ------------------------------------------------------------------ protocol
    @property
    def n_task(self) -> int:
        """Three task rows (x, y, z in the world frame)."""
        return 3

    @property
    def dof(self) -> int:
        """Number of joints of the chain."""
        return self._dof

    def tcp_position(self, q: FloatArray) -> FloatArray:
        """TCP positions in m, shape ``(n, 3)`` for ``q`` of shape ``(n, dof)``.

        Raises
        ------
        InputError
            ``q`` is not of shape ``(n, dof)``.
        """
        q = self._check(q)
        out = np.empty((q.shape[0], 3))
        if q.shape[0] <= SCALAR_MAX:
            for j, row in enumerate(q):
                out[j] = self._prog_tcp(list(row))[0]
            return out
        for s in range(0, q.shape[0], self.chunk):
            qt = np.ascontiguousarray(q[s : s + self.chunk].T)
            p, _ = self._prog_tcp(qt)
            for r in range(3):
                out[s : s + self.chunk, r] = p[r]
        return out

    def jacobian(self, q: FloatArray) -> FloatArray:
        """Translational TCP Jacobians (world-aligned), shape ``(n, 3, dof)``.

        Raises
        ------
        InputError
            ``q`` is not of shape ``(n, dof)``.
        """
        return self.forward(q)[1]

    def forward(self, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """TCP positions ``(n, 3)`` and Jacobians ``(n, 3, dof)`` in one pass.

        Raises
        ------
        InputError
            ``q`` is not of shape ``(n, dof)``.
        """
        q = self._check(q)
        n = q.shape[0]
        pos = np.empty((n, 3))
        jac = np.empty((n, 3, self._dof))
        if n <= SCALAR_MAX:
            # numpy float64 scalars: same IEEE operations and ufuncs, far less call overhead
            for j, row in enumerate(q):
                p, cols = self._prog_jac(list(row))
                pos[j] = p
                jac[j] = np.asarray(cols, dtype=np.float64).T
            return pos, jac
        for s in range(0, n, self.chunk):
            qt = np.ascontiguousarray(q[s : s + self.chunk].T)
            p, cols = self._prog_jac(qt)
            blk = jac[s : s + self.chunk]
            for r in range(3):
                pos[s : s + self.chunk, r] = p[r]
                for i, col in enumerate(cols):
                    blk[:, r, i] = col[r]
        return pos, jac

    def tool_frame(self, q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """TCP position, tool axis and geometric Jacobian of one configuration.

        Parameters
        ----------
        q : ndarray of shape (dof,)

        Returns
        -------
        position : ndarray of shape (3,)
            TCP position in m (world frame).
        axis : ndarray of shape (3,)
            Unit direction of the TCP offset from the last joint, in the world frame (for the
            Panda the hand's z axis: the approach direction of a grasp); zeros when the TCP
            sits on the last joint's origin.
        jacobian : ndarray of shape (6, dof)
            Rows 0–2: translational velocity of the TCP; rows 3–5: angular velocity of the
            last frame (revolute joints' world axes; zero for prismatic joints).

        Raises
        ------
        InputError
            ``q`` is not of shape ``(dof,)``.
        """
        q2 = self._check(np.asarray(q, dtype=np.float64).reshape(1, -1))
        pos, jv = self.forward(q2)
        frames = self._prog_frames(list(q2[0]))
        jac = np.zeros((6, self._dof))
        jac[:3] = jv[0]
        for (revolute, _, _, qi), (rot, _) in zip(self._consts, frames, strict=True):
            if revolute:
                jac[3:, qi] = [float(rot[r][2]) for r in range(3)]
        rot_last = np.array(frames[-1][0], dtype=np.float64)
        t = np.asarray(self._t, dtype=np.float64)
        norm = float(np.linalg.norm(t))
        axis = rot_last @ t / norm if norm > 0 else np.zeros(3)
        return pos[0], axis, jac

    # ------------------------------------------------------------------ core
    def _check(self, q: FloatArray) -> FloatArray:
        q = np.asarray(q, dtype=np.float64)
        if q.ndim != 2 or q.shape[1] != self._dof:
            raise InputError(
                f"expected configurations of shape (n, {self._dof}), got {q.shape}; "
                f"this chain has {self._dof} joints ({', '.join(j.name for j in self.joints)})"
            )
        return q

    def frames(self, qt: FloatArray) -> list[tuple[list[list[_Val]], list[_Val]]]:
        """Rotated joint frames ``F_i`` for one chunk ``qt`` of shape ``(dof, b)`` (low level).

        Returns, per chain joint, ``(R, o)``: ``R`` a 3×3 nested list and ``o`` a 3-list whose
        entries are ``(b,)`` arrays or float constants. A point ``x`` given in the source
        model's joint frame ``T_i`` is at ``R (R0_iᵀ x) + o`` in the world.
        """
        frames: list[tuple[list[list[_Val]], list[_Val]]] = self._prog_frames(qt)
        return frames

    def _forward(
        self,
        qrows: Sequence[_Val],
        trig: Callable[[_Val], tuple[_Val, _Val]],
        *,
        need_jacobian: bool,
        frames_out: list[tuple[list[list[_Val]], list[_Val]]] | None = None,
    ) -> tuple[list[_Val], list[list[_Val]]]:
        """The chain pass: TCP position rows and Jacobian columns from the joint values.

        Run once per mode on symbolic values (:class:`_Tracer`) to generate straight-line numpy
        code; ``qrows[i]`` is joint ``i``'s values and ``trig(v)`` returns ``(cos v, sin v)``.
        """
        # rotation R (3x3 entries) and origin p (3 entries) of the running frame F
        rot: list[list[_Val]] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        org: list[_Val] = [0.0, 0.0, 0.0]
        axes: list[tuple[bool, list[_Val], list[_Val]]] = []
        for revolute, c_rot, c_trans, qi in self._consts:
            # origin of F_i: p + R t
            org = [_add(org[r], _lin(c_trans, rot[r])) for r in range(3)]
            # A = R C
            cols_c = [[c_rot[k][c] for k in range(3)] for c in range(3)]
            a = [[_lin(cols_c[c], rot[r]) for c in range(3)] for r in range(3)]
            qv = qrows[qi]
            if revolute:
                cq, sq = trig(qv)
                rot = [
                    [
                        _add(_mul(a[r][0], cq), _mul(a[r][1], sq)),
                        _sub(_mul(a[r][1], cq), _mul(a[r][0], sq)),
                        a[r][2],
                    ]
                    for r in range(3)
                ]
            else:
                rot = a
                org = [_add(org[r], _mul(a[r][2], qv)) for r in range(3)]
            if need_jacobian:
                axes.append((revolute, [rot[r][2] for r in range(3)], org))
            if frames_out is not None:
                frames_out.append((rot, org))
        tcp = [_add(org[r], _lin(self._t, rot[r])) for r in range(3)]
        cols: list[list[_Val]] = []
        for revolute, z, o in axes:
            if not revolute:
                cols.append(z)
                continue
            d = [_sub(tcp[r], o[r]) for r in range(3)]
            cols.append(
                [
                    _sub(_mul(z[1], d[2]), _mul(z[2], d[1])),
                    _sub(_mul(z[2], d[0]), _mul(z[0], d[2])),
                    _sub(_mul(z[0], d[1]), _mul(z[1], d[0])),
                ]
            )
        return tcp, cols


def _tcp_chain(model: Any, parent_joint: int, tcp_frame: str) -> list[int]:
    """Joint ids from the base to ``parent_joint``; every joint of ``model`` must be on it.

    Raises
    ------
    ConfigError
        A joint off the chain (it does not move the TCP), or no joint at all.
    """
    chain: list[int] = []
    j = parent_joint
    while j > 0:
        chain.append(j)
        j = int(model.parents[j])
    chain.reverse()
    off_chain = [model.names[i] for i in range(1, model.njoints) if i not in chain]
    if off_chain:
        raise ConfigError(
            f"joints {', '.join(off_chain)} do not move the TCP frame {tcp_frame!r}; "
            "hint: lock them (locked={name: value})"
        )
    if not chain:
        raise ConfigError(f"no joint moves the TCP frame {tcp_frame!r}")
    return chain


def _chain_joint(model: Any, i: int, r0_prev: FloatArray) -> ChainJoint:
    """Joint ``i`` of ``model`` folded into the chain after a frame rotated by ``r0_prev``.

    Raises
    ------
    ConfigError
        Not a one-DoF joint, neither a pure rotation nor a pure translation, or not a screw
        motion ``exp(S q)``.
    """
    import pinocchio as pin

    jm = model.joints[i]
    name = model.names[i]
    if jm.nq != 1 or jm.nv != 1:
        raise ConfigError(
            f"joint {name!r} has type {jm.shortname()} (nq={jm.nq}, nv={jm.nv}); only "
            "one-DoF revolute and prismatic joints are supported (hint: continuous joints "
            "need a revolute joint with finite limits)"
        )
    jd = jm.createData()
    qfull = np.zeros(model.nq)  # calc reads q[idx_q]
    jm.calc(jd, qfull)
    s = np.asarray(jd.S, dtype=np.float64).reshape(6)
    lin, ang = s[:3], s[3:]
    kind: Literal["revolute", "prismatic"]
    if np.linalg.norm(lin) < 1e-12 and abs(np.linalg.norm(ang) - 1.0) < 1e-9:
        kind, axis = "revolute", ang
    elif np.linalg.norm(ang) < 1e-12 and abs(np.linalg.norm(lin) - 1.0) < 1e-9:
        kind, axis = "prismatic", lin
    else:
        raise ConfigError(
            f"joint {name!r} of type {jm.shortname()} is neither a pure rotation nor a "
            "pure translation; only revolute and prismatic joints are supported"
        )
    # check the joint really is exp(S q) (guards against unexpected joint types)
    qt = 0.7
    qfull[jm.idx_q] = qt
    jm.calc(jd, qfull)
    expected = pin.exp6(pin.Motion(s * qt))
    if not np.allclose(jd.M.homogeneous, expected.homogeneous, atol=1e-12):
        raise ConfigError(f"joint {name!r} ({jm.shortname()}) is not a screw motion exp(S q)")
    r0 = _axis_frame(axis)
    placement = model.jointPlacements[i]
    return ChainJoint(
        name=name,
        kind=kind,
        rotation=_readonly(_snap(r0_prev.T @ placement.rotation @ r0)),
        translation=_readonly(_snap(r0_prev.T @ placement.translation)),
        q_index=int(jm.idx_q),
        axis_frame=_readonly(r0),
    )


def _readonly(a: FloatArray) -> FloatArray:
    a = np.array(a, dtype=np.float64)
    a.setflags(write=False)
    return a


def _axis_frame(axis: FloatArray) -> FloatArray:
    """A rotation ``R0`` with ``R0 e_z = axis`` (a signed permutation when ``axis`` is ±e_k)."""
    a = _snap(np.asarray(axis, dtype=np.float64) / np.linalg.norm(axis))
    nz = np.flatnonzero(a)
    if nz.size == 1:
        k = int(nz[0])
        sign = float(a[k])
        e = np.eye(3)
        # (e_{k+1}, sign * e_{k+2}, sign * e_k) is right-handed for sign = ±1
        return np.stack([e[(k + 1) % 3], sign * e[(k + 2) % 3], sign * e[k]], axis=1)
    # general axis: complete to an orthonormal right-handed frame
    helper = np.eye(3)[int(np.argmin(np.abs(a)))]
    x = np.cross(helper, a)
    x /= np.linalg.norm(x)
    y = np.cross(a, x)
    return np.stack([x, y, a], axis=1)
