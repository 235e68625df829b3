"""A second, independent FMI master (libcosim via libcosimpy) runs the FMU and agrees with fmpy."""
import numpy as np
from fmpy import read_model_description, simulate_fmu
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


def test_libcosim_runs_and_agrees_with_fmpy(fmu_path):
    step = 1e-3
    n = 1000
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    execution = CosimExecution.from_step_size(step_size=int(step * 1e9))
    slave = CosimLocalSlave(fmu_path=fmu_path, instance_name="gen")
    idx = execution.add_local_slave(slave)
    assert idx == 0
    # a non-default initial value, set through libcosim, must reach the FMU
    # the default machine (flexible-rim prototype, salient-pole model) with an unbalance and a
    # non-default start terminal voltage (a stronger field, a stronger magnetic pull), all set
    # through libcosim's initial values. (The start value of `excitation` would not do: it is
    # the relative field, 1 = the start's own, so the start field E_fd,0 = init.E_fd follows it.)
    start = {"init.V_t": 1.05, "unbalance.mass": 50.0, "unbalance.radius": 4.4}
    for name, value in start.items():
        assert execution.real_initial_value(slave_index=0, variable_reference=vr[name], value=value)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    xs, ys = [], []
    for _ in range(n):
        assert execution.step()
        vals = observer.last_real_values(slave_index=0, variable_references=[vr["shaft.x"], vr["shaft.y"]])
        xs.append(vals[0])
        ys.append(vals[1])
    ref = simulate_fmu(fmu_path, stop_time=n * step, output_interval=step, output=["shaft.x", "shaft.y"],
                       start_values=start)
    default = simulate_fmu(fmu_path, stop_time=n * step, output_interval=step, output=["shaft.x"],
                           start_values={"unbalance.mass": 50.0, "unbalance.radius": 4.4})
    assert np.abs(default["shaft.x"] - ref["shaft.x"]).max() > 1e-3 * np.abs(ref["shaft.x"]).max()
    amp = np.abs(ref["shaft.x"]).max()
    assert amp > 0
    err = max(np.abs(np.array(xs) - ref["shaft.x"][1:n + 1]).max(), np.abs(np.array(ys) - ref["shaft.y"][1:n + 1]).max())
    print(f"libcosim vs fmpy: max relative difference {err / amp:.3e}")
    assert err / amp < 1e-9, err / amp
