"""model: grid, the time-splitting scheme (11) as a fixed sequence of four plugin steps.

    1. ṽ = P_{M^c}(v)               velocity projection on the non-crossing cone (12)
    2. ρ̃, Ẽ = (Id + τṽ)#(ρ, ρṽ)    transport (Remark 3)
    3. ζ = plan of P^{W2}_K(ρ̃)       congestion projection, K = {ρ ≤ 1} (13)
    4. ρ, E from ζ                    reconstruction (Step 4 of Section 3.1)

With ``restitution`` = e > 0 (the top-level key) the scheme also carries each collision's impulse
with the mass and gives e times it once when the collision is over (:mod:`._grid_restitution`), whichever
Step 4 is configured: the law belongs to the reconstruction template, not to a variant's options.

Each entry of the ``scheme`` section names a registered plugin and its options; ``scheme.preset``
names a registered preset that gives every step not named (the default preset is the paper's
scheme). An entry with options and no ``plugin`` takes the preset's plugin and its options, its own
replacing theirs. The steps and presets are found through the registry, as a third party's are;
config.yaml records the four resolved steps.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from schemelab import backends, hookimpl, vectors
from schemelab.errors import PluginNotFound, did_you_mean
from schemelab.grid import State
from schemelab.model import Model
from schemelab.registry import PRESET_KIND
from schemelab.steps import StepContext, StepVariant
from schemelab.variants import parse_variant_entry

from ._grid_restitution import push_per_mass, release

STEP_ORDER = ("velocity_projection", "transport", "congestion_projection", "reconstruction")

SOLVER_PACKAGES = {"newton": "numba"}  # the package a step's own solver is compiled with


@dataclass
class SchemeSettings:
    variants: dict[str, tuple[type[StepVariant], object]]  # kind -> (class, options)


class FourStepGridModel(Model):
    """The Maury-Preux scheme (11) on a uniform grid, Section 3.1."""

    name = "grid"
    summary = "the four-step time-splitting scheme (11) on a uniform 1D/2D/3D grid"
    sections = ("scheme",)
    default = True  # the model of a configuration that names none
    supports_restitution = True

    @classmethod
    def example(cls):
        """Two saturated blocks colliding head-on (Proposition 3), with restitution 1/2."""
        return {"model": cls.name, "restitution": 0.5, "domain": {"lower": [-1.0], "upper": [1.0], "h": 0.02},
                "time": {"tau": 0.01, "t_end": 0.4, "output_every": 0.05},
                "initial": [{"shape": "box", "lower": [-0.6], "upper": [-0.2], "density": 1.0, "velocity": [1.0]},
                            {"shape": "box", "lower": [0.1], "upper": [0.4], "density": 1.0, "velocity": [-1.0]}]}

    @classmethod
    def default_variants(cls, registry) -> dict[str, str]:
        """Step kind -> the variant a configuration that names neither step nor preset gets."""
        preset = registry.get(PRESET_KIND, registry.default(PRESET_KIND))
        return {kind: preset.entry(kind)["plugin"] for kind in STEP_ORDER}

    @classmethod
    def parse(cls, raw, grid, registry):
        section, problems = cls.section(raw, "scheme", "the four steps")
        if problems:
            return None, {}, problems
        variants, resolved = {}, {}
        accepted = ("preset", *STEP_ORDER)
        for key in section:
            if key not in accepted:
                problems.append((f"scheme.{key}",
                                 f"unknown step{did_you_mean(key, accepted)}; accepted: {', '.join(accepted)}"))
        default = registry.get(PRESET_KIND, registry.default(PRESET_KIND))
        try:
            preset = registry.get(PRESET_KIND, section.get("preset", default.name), "scheme.preset")
        except PluginNotFound as exc:
            return None, {}, problems + exc.problems
        for kind in STEP_ORDER:
            # a preset may leave steps to the default's
            given, preset_entry = section.get(kind), (preset if kind in preset.steps else default).entry(kind)
            if given is None:
                given = preset_entry
            elif isinstance(given, dict) and "plugin" not in given:
                given = {**preset_entry, **given}
            variant, options, entry, errs = parse_variant_entry(kind, given, grid, registry, f"scheme.{kind}",
                                                                preset_entry.get("plugin"))
            problems += errs
            if variant is not None:
                variants[kind] = (variant, options)
                resolved[kind] = entry
        return SchemeSettings(variants), {"scheme": resolved}, problems

    def __init__(self, grid, tau, settings: SchemeSettings, registry):
        super().__init__(grid, tau, settings, registry)
        self.steps = {kind: variant(options, grid) for kind, (variant, options) in settings.variants.items()}

    def start(self, resolved: dict) -> None:
        self.accumulated = np.zeros((self.grid.size, self.grid.dim))  # ρa, the collision impulses not yet released

    def internal_state(self) -> dict:
        return {"accumulated_impulse": self.accumulated} if self.restitution > 0 else {}

    def restore(self, arrays: dict) -> None:
        # a checkpoint of a run without restitution has no impulses pending
        self.accumulated = arrays.get("accumulated_impulse", np.zeros((self.grid.size, self.grid.dim)))

    def timing_columns(self):
        return [f"time_{kind}" for kind in STEP_ORDER]

    def diagnostic_columns(self):
        columns = ["projection_com_shift"] + (["restitution_released", "restitution_capped"]
                                              if self.restitution > 0 else [])
        for kind in STEP_ORDER:
            columns += [f"{kind}_{key}" for key in self.steps[kind].diagnostics]
        return columns

    def versions(self):
        names = set()
        for step in self.steps.values():
            backend = getattr(step.options, "backend", None)
            if backend is not None:
                names.update(backends.as_chain(backend))
        # a step's own solver (neighbour-qp's newton) is schemelab's code: record what it runs on
        packages = {name if name in backends.registered() else SOLVER_PACKAGES.get(name) for name in names}
        return backends.backend_versions(sorted((packages - {None}) | {"qpsolvers"}))

    def step(self, state: State, ctx: StepContext):
        steps, timings, info = self.steps, {}, {}

        start = time.perf_counter()
        projected = steps["velocity_projection"].project(state.density, state.velocity(), ctx)
        timings["velocity_projection"] = time.perf_counter() - start

        start = time.perf_counter()
        carried = None
        if self.restitution > 0:  # Step 1's impulse ṽ - v and the impulses so far, a, move with the mass
            so_far = vectors.divided(self.accumulated, state.density, np.flatnonzero(state.density > 0))
            carried = np.concatenate([projected.velocity - state.velocity(), so_far], axis=1)
        moved = steps["transport"].transport(state.density, projected.velocity, ctx, carried)
        timings["transport"] = time.perf_counter() - start

        start = time.perf_counter()
        plan = steps["congestion_projection"].project(moved.density, ctx)  # reports ρ̃ to ctx.observer
        timings["congestion_projection"] = time.perf_counter() - start

        start = time.perf_counter()
        rebuilt = steps["reconstruction"].reconstruct(moved.density, moved.momentum, plan, ctx)
        if self.restitution > 0:
            rebuilt.momentum, info["restitution_released"], info["restitution_capped"] = \
                self._restitution(moved, plan, rebuilt)
        timings["reconstruction"] = time.perf_counter() - start

        info["projection_com_shift"] = float(np.linalg.norm(plan.mean_displacement()))
        for kind, result_info in zip(STEP_ORDER, (projected.info, moved.info, plan.info, rebuilt.info)):
            for key in steps[kind].diagnostics:
                info[f"{kind}_{key}"] = result_info.get(key, 0)
        info.update({f"time_{kind}": seconds for kind, seconds in timings.items()})
        return State(ctx.t + ctx.tau, rebuilt.density, rebuilt.momentum, plan.pressure), info

    def _restitution(self, moved, plan, rebuilt):
        """The restitution law across steps (:mod:`._grid_restitution`): this step's impulse ρJ = ρ(ṽ - v)
        moved with the mass plus Step 3's ρd/τ, added to ρa; a quiet cluster gets e·a."""
        grid, d = self.grid, self.grid.dim
        pushed = push_per_mass(grid, plan, moved.density,
                               np.concatenate([moved.momentum, moved.carried], axis=1))
        without_step3, step1, so_far = pushed[:, :d], pushed[:, d:2 * d], pushed[:, 2 * d:]
        impulse = step1 + rebuilt.momentum - without_step3
        momentum, self.accumulated, released, capped = release(grid, rebuilt.density, rebuilt.momentum, impulse,
                                                               so_far + impulse, self.restitution)
        return momentum, released, capped


@hookimpl
def schemelab_register_models(register):
    register(FourStepGridModel)
