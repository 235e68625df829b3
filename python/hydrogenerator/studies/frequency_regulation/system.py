"""The frequency-regulation plant as an SSP system: generator, turbine, governor and grid.

`build(out_dir, params)` writes an SSP 1.0 system structure (SystemStructure.ssd with one
parameter file per component, the four FMUs under resources/) as a directory — which libcosim
reads — and zipped as FrequencyRegulation.ssp — which fmpy.ssp reads.

Signals (all SI):
    grid.f            -> generator.f_grid      grid frequency [Hz]
    generator.P_el    -> grid.P_gen            electrical power [W]
    generator.speed   -> governor.speed        rotor speed [rad/s]
    generator.speed   -> turbine.speed
    governor.gate     -> turbine.gate          gate opening [1]
    turbine.T_hyd     -> generator.T_hyd       hydraulic torque [N m]
"""
import os
import shutil
import zipfile
from xml.sax.saxutils import quoteattr

FMUS = {"generator": "HydroGenerator", "turbine": "HydroTurbine", "governor": "HydroGovernor", "grid": "PowerGrid"}

CONNECTIONS = [
    ("grid", "f", "generator", "f_grid"),
    ("generator", "P_el", "grid", "P_gen"),
    ("generator", "speed", "governor", "speed"),
    ("generator", "speed", "turbine", "speed"),
    ("governor", "gate", "turbine", "gate"),
    ("turbine", "T_hyd", "generator", "T_hyd"),
]

# outputs recorded besides the connected ones
OBSERVED = {
    "generator": ["speed", "P_el", "T_el", "angle", "load_angle", "bearing.Fx", "bearing.Fy", "airgap.min",
                  "rim.expansion", "shaft.x", "shaft.y", "Q_el", "V_t", "E_fd"],
    "turbine": ["T_hyd", "P_mech", "flow", "head"],
    "governor": ["gate"],
    "grid": ["f", "P_load"],
}

SSD_NS = ('xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
          'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
          'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')


def connectors(component):
    """(name, kind) of the connectors of a component: inputs it receives, outputs it sends or we observe."""
    ins = [c[3] for c in CONNECTIONS if c[2] == component]
    outs = [c[1] for c in CONNECTIONS if c[0] == component]
    outs += [o for o in OBSERVED[component] if o not in outs]
    return [(n, "input") for n in dict.fromkeys(ins)] + [(n, "output") for n in dict.fromkeys(outs)]


def _type_element(value, fmi_type):
    """ssv value element of the FMU variable's own type (the FMU's model description decides)."""
    if fmi_type == "Boolean":
        return f'<ssv:Boolean value="{str(bool(value)).lower()}"/>'
    if fmi_type == "Integer":
        return f'<ssv:Integer value="{int(value)}"/>'
    if fmi_type == "String":
        return f'<ssv:String value={quoteattr(str(value))}/>'
    return f'<ssv:Real value="{float(value)!r}"/>'


def write_ssv(path, name, values, types):
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet {SSD_NS} version="1.0" name={quoteattr(name)}>', '  <ssv:Parameters>']
    for k, v in values.items():
        lines.append(f'    <ssv:Parameter name={quoteattr(k)}>{_type_element(v, types[k])}</ssv:Parameter>')
    lines += ['  </ssv:Parameters>', '</ssv:ParameterSet>', '']
    with open(path, "w") as f:
        f.write("\n".join(lines))


def write_ssd(path, params, stop_time):
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<ssd:SystemStructureDescription {SSD_NS} version="1.0" name="FrequencyRegulation">',
           '  <ssd:System name="Plant">', '    <ssd:Elements>']
    for comp, fmu in FMUS.items():
        out.append(f'      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" '
                   f'source="resources/{fmu}.fmu">')
        out.append('        <ssd:Connectors>')
        for name, kind in connectors(comp):
            out.append(f'          <ssd:Connector name="{name}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        out.append('        </ssd:Connectors>')
        if params.get(comp):
            out.append('        <ssd:ParameterBindings>')
            out.append(f'          <ssd:ParameterBinding source="resources/{comp}.ssv"/>')
            out.append('        </ssd:ParameterBindings>')
        out.append('      </ssd:Component>')
    out += ['    </ssd:Elements>', '    <ssd:Connections>']
    for a, ac, b, bc in CONNECTIONS:
        out.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>')
    out += ['    </ssd:Connections>', '  </ssd:System>',
            f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{float(stop_time)!r}"/>',
            '</ssd:SystemStructureDescription>', '']
    with open(path, "w") as f:
        f.write("\n".join(out))


def build(out_dir, fmu_dir, params, stop_time):
    """Write the system to `out_dir` (directory form) and `out_dir`.ssp (zip); return both paths."""
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    res = os.path.join(out_dir, "resources")
    os.makedirs(res)
    from fmpy import read_model_description
    for comp, fmu in FMUS.items():
        path = os.path.join(res, fmu + ".fmu")
        shutil.copy(os.path.join(fmu_dir, fmu + ".fmu"), path)
        if params.get(comp):
            types = {v.name: v.type for v in read_model_description(path).modelVariables}
            write_ssv(os.path.join(res, comp + ".ssv"), comp, params[comp], types)
    ssd = os.path.join(out_dir, "SystemStructure.ssd")
    write_ssd(ssd, params, stop_time)
    ssp = out_dir.rstrip("/") + ".ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        for root, _, files in os.walk(out_dir):
            for f in sorted(files):
                p = os.path.join(root, f)
                z.write(p, os.path.relpath(p, out_dir))
    return out_dir, ssp
