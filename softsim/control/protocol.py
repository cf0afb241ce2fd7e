"""The controller protocol: what the runner asks of a controller, and how one is named and made.

The runner (:func:`softsim.sim.run`) prepares a controller once for a scene and a plan, then asks
it every control tick for the actuator commands. Anything with the attributes and methods of
:class:`ControllerProtocol` will do: the three shipped controllers (subclasses of
:class:`softsim.control.Controller`) and a user's own class, which a scenario names by import path::

    [control]
    controller = "my_package.module:MyController"
    rate = 50.0

    [control.params]          # keyword arguments of MyController(...)
    gain = 2.0

:func:`make` builds either: a shipped name gives the shipped class with the scenario's gains and
rate; an import path is imported (from ``sys.path``, else beside the scenario file or in the
current folder), called with the ``[control.params]`` table as keyword arguments (plus ``rate``
and ``gains`` from ``[control]`` where its signature takes them and the table does not set them),
checked against the protocol and wrapped in :class:`CheckedController`, which checks every command
it returns. An unknown path, a missing attribute or method and a bad command are one-line
:class:`ControllerError` messages that name the controller.

The user's code runs inside the same boundary (:func:`user_code`): whatever its import, its
constructor, ``prepare()`` or ``command()`` raises, a ``sys.exit()`` included, becomes one
:class:`ControllerError` naming the controller, the call and the exception (its traceback in the
error's ``detail``, which ``--verbose`` prints). Each ``command()`` has a wall-time limit
(:data:`COMMAND_TIMEOUT`, ``[control] command_timeout``): a call still running past it is stopped
with one line.

The batch runner (:func:`softsim.sim.batch.run_batch`) asks N prepared controllers for a tick
together through :func:`softsim.control.batching.batch_for`: a class may define a classmethod
``batched(controllers)`` returning an object whose ``command_batch(t, measurement)`` gives every
world's commands as arrays (the shipped three do); without one, and for a user's controller made
here (its every command checked), each world's own ``command`` is called in turn.
"""

from __future__ import annotations

import copy
import inspect
import math
import signal
import threading
import time
import traceback
from collections.abc import Callable, Iterable, Mapping
from contextlib import contextmanager
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from softsim.control.controllers import SHIPPED, Command, Gains, Measurement, SceneInfo
from softsim.errors import InputError
from softsim.interrupts import Interrupted
from softsim.registry import describe_exception, is_import_path, load_object

if TYPE_CHECKING:
    from collections.abc import Iterator

    from softsim.plan import Plan


COMMAND_TIMEOUT = 1.0
"""Default wall-time limit (s) of one ``command()`` call of a user's controller
(``[control] command_timeout``). The shipped controllers answer in well under a millisecond (the
shipped runs go 16 to 18 times faster than real time at 50 Hz: about 1.2 ms a tick for the
command, the measurement and the physics together, ``benchmarks/results/throughput.md``), so a
call that takes a second is a controller that is stuck or far too slow to run a plan of minutes."""


class ControllerError(InputError):
    """A controller that cannot be made or misbehaves; the message names the controller.

    ``detail``: the user's traceback where the controller's own code raised (``--verbose``).
    """

    detail: str | None = None


class _CommandTimeout(BaseException):
    """Raised inside a stuck ``command()`` by the wall-time alarm. A ``BaseException``, so a
    controller's own ``except Exception`` does not swallow it."""


def _describe(exc: BaseException) -> str:
    """``raised KeyError: 'x'``, or ``called sys.exit(3)`` for a ``SystemExit``."""
    return describe_exception(exc, "a controller")


@contextmanager
def user_code(label: str, call: str) -> Iterator[None]:
    """Inside: whatever the user's controller code raises, a ``SystemExit`` included, becomes one
    :class:`ControllerError` naming the controller (``label``), the ``call`` and the exception.

    Our own :class:`ControllerError` passes unchanged, and so do Ctrl-C and the termination
    signals (:class:`softsim.interrupts.Interrupted`), which end the run as they always do.
    """
    try:
        yield
    except (ControllerError, KeyboardInterrupt, Interrupted, _CommandTimeout):
        raise
    except BaseException as exc:  # SystemExit, GeneratorExit: the user's code ended wrongly
        error = ControllerError(f"controller {label}: {call} {_describe(exc)}")
        error.detail = "".join(traceback.format_exception(exc)).rstrip()
        raise error from None


@runtime_checkable
class ControllerProtocol(Protocol):
    """What the runner needs of a controller (SI units, the hole frame of :class:`SceneInfo`).

    ``name`` labels the run (``report.json``'s ``controller``); ``rate`` is the control rate (Hz:
    the runner asks for a command every ``1 / rate`` s, rounded to whole physics steps);
    ``needs_measurement`` says whether :meth:`command` reads the simulated arm (the runner then
    measures it every tick; otherwise it passes ``None``). The shipped controllers also carry
    their closed-loop ``gains`` (:class:`softsim.control.Gains`); a user's controller need not.
    """

    name: str
    rate: float
    needs_measurement: bool

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        """Called once before the run (and before the pre-roll) with the scene's actuators,
        servo gains and limits and the plan (sampled times, configurations, depths, tip
        references); precompute here whatever depends on the plan only."""

    def command(self, t: float, measurement: Measurement | None) -> Command:
        """The commands at plan time ``t`` (s): the slide position (m; None leaves it where it
        is, and it must be None when the scene's slide is locked) and one control value per
        tendon actuator (m of length for ``actuator = "length"``, N for tension motors), with
        optional planned rates the runner ramps them at over the tick."""


def load_class(path: str, search: Iterable[str | Path] = ()) -> object:
    """The object an import path ``package.module:Class`` names (``search``: folders to look in
    first, e.g. the scenario file's; :func:`softsim.registry.load_object`)."""
    if not is_import_path(path):
        raise ControllerError(
            f"controller {path!r}: expected one of {', '.join(SHIPPED.names())} or an import path "
            '"package.module:Class"'
        )
    obj = load_object(
        path,
        search,
        label="controller",
        error=ControllerError,
        passes=(Interrupted, _CommandTimeout),
        who="a controller",
    )
    if not callable(obj):
        raise ControllerError(
            f"controller {path}: {path.partition(':')[2]} is not a class or factory"
        )
    return obj


def check_controller(controller: object, label: str) -> None:
    """Raise :class:`ControllerError` unless ``controller`` has what the protocol asks."""
    for method in ("prepare", "command"):
        if not callable(getattr(controller, method, None)):
            raise ControllerError(
                f"controller {label}: missing method {method}() (see softsim.control.protocol)"
            )
    for attr in ("name", "rate", "needs_measurement"):
        if not hasattr(controller, attr):
            raise ControllerError(
                f"controller {label}: missing attribute {attr} (see softsim.control.protocol)"
            )
    if not isinstance(controller.name, str) or not controller.name:
        raise ControllerError(
            f"controller {label}: name: expected a string, got {controller.name!r}"
        )
    rate = controller.rate
    if not _scalar(rate) or not math.isfinite(float(rate)):
        raise ControllerError(f"controller {label}: rate: expected a number of Hz, got {rate!r}")
    if rate <= 0.0:
        raise ControllerError(f"controller {label}: rate: expected a number > 0 (Hz), got {rate!r}")
    if not isinstance(controller.needs_measurement, bool):
        raise ControllerError(
            f"controller {label}: needs_measurement: expected true or false, "
            f"got {controller.needs_measurement!r}"
        )


class _Alarm:
    """The wall-time limit of one call: SIGALRM raises :class:`_CommandTimeout` inside it (main
    thread; elsewhere, where Python delivers no signal, the call is timed and refused after it
    returns). A previous SIGALRM handler is put back afterwards, and the timer cleared."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds

    @staticmethod
    def _ring(signum: int, frame: FrameType | None) -> None:
        raise _CommandTimeout

    @contextmanager
    def __call__(self) -> Iterator[None]:
        if threading.current_thread() is not threading.main_thread():
            start = time.perf_counter()
            yield
            if time.perf_counter() - start > self.seconds:
                raise _CommandTimeout
            return
        previous = signal.signal(signal.SIGALRM, self._ring)
        signal.setitimer(signal.ITIMER_REAL, self.seconds)
        try:
            yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGALRM, previous)


class CheckedController:
    """A user's controller behind checks of what it returns, so a bad command stops the run with
    one line naming the controller instead of a NumPy or MuJoCo error deep in the runner.

    Every call into the user's code runs inside :func:`user_code`, and each ``command()`` under a
    wall-time limit of ``timeout`` seconds (:data:`COMMAND_TIMEOUT`).
    """

    def __init__(
        self,
        inner: ControllerProtocol,
        label: str,
        gains: Gains | None = None,
        timeout: float = COMMAND_TIMEOUT,
    ) -> None:
        with user_code(label, "reading its attributes"):
            check_controller(inner, label)
            self.name: str = inner.name
            self.rate = float(inner.rate)
            self.needs_measurement: bool = inner.needs_measurement
            own = getattr(inner, "gains", None)
        self.inner = inner
        self.label = label
        self.gains: Gains = own if isinstance(own, Gains) else gains or Gains()
        self.timeout = float(timeout)
        self._alarm = _Alarm(self.timeout)
        self._ntendon = 0
        self._locked = True

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        """Remember the scene's tendon count and slide, then prepare the user's controller."""
        self._ntendon = int(np.asarray(scene.rest_lengths).size)
        self._locked = bool(scene.slide_locked)
        with user_code(self.label, "prepare()"):
            self.inner.prepare(scene, plan)

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        """The user's command at ``t``, checked: a :class:`Command`, finite values, one per
        tendon actuator, a slide only when the slide is free; within the wall-time limit."""
        where = f"controller {self.label}: command(t={t:.4g})"
        try:
            with self._alarm(), user_code(self.label, f"command(t={t:.4g})"):
                cmd = self.inner.command(t, measurement)
        except _CommandTimeout:
            raise ControllerError(
                f"{where} ran past its wall-time limit of {self.timeout:g} s and was stopped "
                "(raise [control] command_timeout for a controller that needs longer)"
            ) from None
        if not isinstance(cmd, Command):
            raise ControllerError(
                f"{where} returned {type(cmd).__name__}, expected a softsim.control.Command"
            )
        for field, value in (("tendons", cmd.tendons), ("tendon_rate", cmd.tendon_rate)):
            if value is None and field == "tendon_rate":
                continue
            arr = np.asarray(value, dtype=float) if _numeric(value) else None
            if arr is None or arr.shape != (self._ntendon,) or not np.all(np.isfinite(arr)):
                shown = np.shape(value) if arr is not None else type(value).__name__
                raise ControllerError(
                    f"{where}: {field}: expected {self._ntendon} finite numbers, got {shown}"
                )
        if cmd.slide is not None and self._locked:
            raise ControllerError(f"{where}: slide: the scene's slide is locked, expected None")
        for field, value in (("slide", cmd.slide), ("slide_rate", cmd.slide_rate)):
            if value is not None and not (_scalar(value) and math.isfinite(float(value))):
                raise ControllerError(f"{where}: {field}: expected a finite number, got {value!r}")
        return cmd


def _numeric(value: object) -> bool:
    try:
        return np.asarray(value).dtype.kind in "iuf"
    except (TypeError, ValueError):
        return False


def _scalar(value: object) -> bool:
    return isinstance(value, int | float | np.number) and not isinstance(value, bool)


def make(
    name: str,
    gains: Gains | None = None,
    rate: float = 100.0,
    *,
    params: Mapping[str, Any] | None = None,
    search: Iterable[str | Path] = (),
    timeout: float = COMMAND_TIMEOUT,
) -> ControllerProtocol:
    """A controller by shipped name (``open_loop``, ``compensated``, ``closed_loop``) or by import
    path ``package.module:Class`` (called with ``params`` as keyword arguments; see the module
    docstring); ``search`` are folders to import from after ``sys.path``, ``timeout`` the
    wall-time limit (s) of each of a user's controller's commands."""
    params = dict(params or {})
    if name in SHIPPED.names():
        if params:
            raise ControllerError(
                f"controller {name}: takes no [control.params] (only a controller named by "
                f"import path does), got {', '.join(sorted(params))}"
            )
        return SHIPPED.get(name)(gains, rate)
    factory = load_class(name, search)
    kwargs = _arguments(name, factory, params, gains, rate)
    with user_code(name, f"constructing it ({name.partition(':')[2]}(...))"):
        made = factory(**kwargs)
    return CheckedController(made, name, gains, timeout)


_KINDS: dict[type, tuple[tuple[type, ...], str]] = {
    bool: ((bool,), "true or false"),
    int: ((int,), "an integer"),
    float: ((int, float), "a number"),
    str: ((str,), "a string"),
}
"""What a parameter of a user's controller accepts, by the type of its default or annotation."""


def _kind(p: inspect.Parameter) -> type | None:
    """The plain type (bool, int, float, str) a parameter declares by annotation or default."""
    note = p.annotation
    names = {"bool": bool, "int": int, "float": float, "str": str}
    if isinstance(note, str):
        note = names.get(note.strip(), None)
    if note in _KINDS:
        return note  # type: ignore[no-any-return]
    default = p.default
    if default is not p.empty and type(default) in _KINDS:
        return type(default)
    return None


def _check_kind(name: str, key: str, value: object, p: inspect.Parameter) -> None:
    """Refuse a ``[control.params]`` value of another type than the parameter declares."""
    kind = _kind(p)
    if kind is None:
        return
    accepted, words = _KINDS[kind]
    if isinstance(value, bool) and kind is not bool:
        accepted = ()
    if not isinstance(value, accepted):
        source = "annotation" if p.annotation is not p.empty else f"default {p.default!r}"
        raise ControllerError(
            f"controller {name}: [control.params] {key}: expected {words} (its {source}), "
            f"got {value!r}"
        )


def _arguments(
    name: str,
    factory: Callable[..., object],
    params: dict[str, Any],
    gains: Gains | None,
    rate: float,
) -> dict[str, Any]:
    """Keyword arguments for a user's controller: a copy of ``params``, plus ``rate`` and
    ``gains`` where its signature takes them and ``params`` does not set them; each value of
    ``params`` of the type the parameter declares (by annotation or default)."""
    kwargs = copy.deepcopy(params)
    try:
        accepted = dict(inspect.signature(factory).parameters)
    except (TypeError, ValueError):  # a builtin without a signature: pass params as they are
        return kwargs
    takes_any = any(p.kind is p.VAR_KEYWORD for p in accepted.values())
    named = [k for k, p in accepted.items() if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)]
    for key, value in (("rate", rate), ("gains", gains)):
        if key not in kwargs and value is not None and (key in named or takes_any):
            kwargs[key] = value
    for key in kwargs:
        if key not in named and not takes_any:
            raise ControllerError(
                f"controller {name}: [control.params] {key}: not a parameter of it; "
                f"expected any of {', '.join(named) or 'none'}"
            )
    for key, p in accepted.items():
        if key in named and p.default is p.empty and key not in kwargs:
            raise ControllerError(
                f"controller {name}: [control.params] {key}: missing (a required parameter)"
            )
    for key, value in params.items():
        if key in named:
            _check_kind(name, key, value, accepted[key])
    return kwargs
