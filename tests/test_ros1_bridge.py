"""The ROS 1 node's message conversions (no ROS needed)."""

from types import SimpleNamespace

import numpy as np
import pytest

from letgo.core.frames import JOINT_NAMES
from letgo.ros1.bridge import (
    EFFORT_CONTROLLERS,
    BridgeError,
    JointStateMap,
    biotac_arrays,
    effort_commands,
)
from letgo.ros1.node import NodeParams


def biotac_all(n_electrodes: int = 19) -> SimpleNamespace:
    # slot k carries pdc 100 k and electrodes 1000 k + i, so the mapping is visible
    tactiles = [
        SimpleNamespace(pdc=100 * k, electrodes=[1000 * k + i for i in range(n_electrodes)])
        for k in range(5)
    ]
    return SimpleNamespace(tactiles=tactiles)


def test_biotac_all_slots_map_to_th_ff_mf() -> None:
    pdc, el = biotac_arrays(biotac_all())
    np.testing.assert_array_equal(pdc, [400, 0, 100])  # TH is slot 4, FF 0, MF 1
    np.testing.assert_array_equal(el[0], 4000 + np.arange(19))
    assert el.shape == (3, 19)


def test_biotac_all_of_the_wrong_layout_is_refused() -> None:
    with pytest.raises(BridgeError, match="slot 4 \\(TH\\) has 18 electrodes"):
        biotac_arrays(biotac_all(18))
    with pytest.raises(BridgeError, match="4 tactiles"):
        biotac_arrays(SimpleNamespace(tactiles=biotac_all().tactiles[:4]))


def test_joint_states_are_picked_by_name_in_any_order() -> None:
    names = ["rh_" + j for j in reversed(JOINT_NAMES)] + ["rh_RFJ1"]
    pos = [float(i) for i in range(len(names))]
    m = JointStateMap("rh_")
    q = m.positions_rad(names, pos)
    assert q[0] == pos[names.index("rh_WRJ2")] and q[-1] == pos[names.index("rh_THJ1")]
    tau = m.efforts_Nm(names, [2.0 * x for x in pos], units_per_Nm=2.0)
    np.testing.assert_array_equal(tau, q)
    assert m.efforts_Nm(names, []) is None
    with pytest.raises(BridgeError, match="lacks joints"):
        m.positions_rad(names[1:], pos[1:])
    with pytest.raises(BridgeError, match="positions"):
        m.positions_rad(names, pos[:-1])


def test_effort_commands_couple_j1_j2_and_refuse_nan() -> None:
    tau = np.arange(15, dtype=float)
    cmd = effort_commands(tau, units_per_Nm=10.0)
    assert set(cmd) == set(EFFORT_CONTROLLERS)
    i = {n: k for k, n in enumerate(JOINT_NAMES)}
    assert cmd["ffj0"] == pytest.approx(10 * (tau[i["FFJ1"]] + tau[i["FFJ2"]]) / 2)
    assert cmd["thj5"] == pytest.approx(10 * tau[i["THJ5"]])
    tau[3] = np.nan
    with pytest.raises(BridgeError, match="finite"):
        effort_commands(tau)
    with pytest.raises(BridgeError):
        effort_commands(np.zeros(14))


def test_node_parameters_are_checked() -> None:
    assert NodeParams().tactile_topic == "/rh/tactile"
    with pytest.raises(ValueError, match="sensor_timeout_s"):
        NodeParams(sensor_timeout_s=0.0)
    with pytest.raises(ValueError, match="joint"):
        NodeParams(effort_topic="/no/placeholder")
    with pytest.raises(ValueError, match="unknown joints"):
        NodeParams(effort_controllers={"ffj0": ("FFJ9",)})
    with pytest.raises(ValueError, match="15"):
        NodeParams(hold_efforts_Nm=(1.0, 2.0))


def test_the_controller_parameter_overrides_letgos_config_and_refuses_unknown_names() -> None:
    from letgo.ros1.node import controller_config_from

    assert controller_config_from(None) == controller_config_from({})
    cfg = controller_config_from(
        {"release_rule": "sequential", "impact_rate_N_per_s": None,
         "release_lock_directions": ["up"]}
    )  # fmt: skip
    assert cfg.release_rule == "sequential" and cfg.impact_rate_N_per_s is None
    assert cfg.release_lock_directions == ("up",)
    with pytest.raises(ValueError, match="t_th"):
        controller_config_from({"t_th": 0.2})  # the field is t_th_s: never silently ignored
    with pytest.raises(ValueError, match="release_rule"):
        controller_config_from({"release_rule": "coin"})
