<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydroGenerator" instantiationToken="{6c210e2d-327e-c03d-5524-2b6bc706dc86}" description="Hydropower generator rotor and guide bearings: shaft orbit, bearing loads, magnetic pull and air gap (co-simulation)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HydroGenerator" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
      <DisplayUnit name="MN.m" factor="1e-6"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
      <DisplayUnit name="MW" factor="1e-6"/>
    </Unit>
    <Unit name="var">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kvar" factor="0.001"/>
      <DisplayUnit name="Mvar" factor="1e-6"/>
    </Unit>
    <Unit name="VA">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kVA" factor="0.001"/>
      <DisplayUnit name="MVA" factor="1e-6"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
      <DisplayUnit name="kV" factor="0.001"/>
    </Unit>
    <Unit name="T">
      <BaseUnit kg="1" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="BearingModel">
      <Item name="linear" value="0" description="Linear guide bearings (stiffness and damping coefficients)."/>
      <Item name="tilting_pad" value="1" description="Tilting-pad guide bearings (bearing.upper.*, bearing.lower.*)."/>
    </EnumerationType>
    <EnumerationType name="MagneticModel">
      <Item name="linear" value="0" description="Linear per-pole law (stiffness magnetic.k_m or k_radial)."/>
      <Item name="maxwell" value="1" description="Normal Maxwell stress of the fundamental air-gap field (nonlinear)."/>
    </EnumerationType>
    <EnumerationType name="ShapeCase">
      <Item name="two_shapes" value="0" description="Each edge its own shape."/>
      <Item name="mean" value="1" description="Mean shape on both edges."/>
      <Item name="upper_only" value="2" description="Upper edge carries upper+lower, lower edge none."/>
    </EnumerationType>
    <EnumerationType name="ElectricalModel">
      <Item name="paper_b" value="0" description="Paper B&apos;s tangential pole force (magnetic.k_tangential, magnetic.c_tangential, magnetic.torque_law)."/>
      <Item name="salient_pole" value="1" description="Two-axis salient-pole model with field and damper circuits (GENSAL / model 2.1) on electrical.x_grid."/>
    </EnumerationType>
    <EnumerationType name="RimReduction">
      <Item name="none" value="0" description="The full ring of curved-beam elements (3 DOFs per node)."/>
      <Item name="modal" value="1" description="The ring on rim.modes fixed-interface modes plus static corrections; hub, rotor and electrical states physical."/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log all events (state changes, parameter resolution)."/>
    <Category name="logSingularLinearSystems" description="Log singular linear systems."/>
    <Category name="logNonlinearSystems" description="Log nonlinear systems (Newton iterations of the implicit solver)."/>
    <Category name="logDynamicStatesSelection" description="Log dynamic state selection."/>
    <Category name="logStatusWarning" description="Log messages when returning fmi3Warning status."/>
    <Category name="logStatusDiscard" description="Log messages when returning fmi3Discard status."/>
    <Category name="logStatusError" description="Log messages when returning fmi3Error status."/>
    <Category name="logStatusFatal" description="Log messages when returning fmi3Fatal status."/>
    <Category name="logStatusPending" description="Log messages when returning fmi3Pending status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="f_grid" valueReference="1" description="Grid (electrical) frequency; mechanical speed 4*pi*f_grid/n." causality="input" variability="continuous" unit="Hz" min="0.0" max="1000.0" start="50.0"/>
    <Float64 name="excitation" valueReference="2" description="Relative field excitation, 1 = the start&apos;s field: salient_pole, field voltage E_fd = excitation * init.E_fd; paper_b, the magnetic forces scale with its square. 0: the unmagnetised machine (no magnetic force in any model)." causality="input" variability="continuous" unit="1" min="0.0" max="5.0" start="1.0"/>
    <Float64 name="T_hyd" valueReference="3" description="Turbine (hydraulic) torque on the rotor, driving it when positive; the machine starts at the operating point where T_el balances it (tilting_pad_rig: not used)." causality="input" variability="continuous" unit="N.m" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    <Float64 name="V_grid" valueReference="4" description="Grid voltage magnitude [pu of electrical.rated_voltage] behind electrical.x_grid (salient_pole; 0: a bolted fault at the grid bus)." causality="input" variability="continuous" unit="1" min="0.0" max="2.0" start="1.0"/>
    <Float64 name="grid.angle" valueReference="5" description="Grid voltage angle [rad, electrical] in the frame turning at electrical.rated_frequency (the convention of RMS tools), used with grid.use_angle instead of integrating f_grid; within a step the angle follows f_grid." causality="input" variability="continuous" unit="rad" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Boolean name="breaker" valueReference="6" description="Generator breaker closed: the stator field turns with the grid and the tangential magnetic forces (T_el) act; open: no electrical torque, the excitation&apos;s radial pull stays." causality="input" variability="discrete" start="true"/>
    <Float64 name="shaft.x" valueReference="7" description="Rotor (hub) centre displacement x in the stator frame." causality="output" variability="continuous" unit="m"/>
    <Float64 name="shaft.y" valueReference="8" description="Rotor (hub) centre displacement y in the stator frame." causality="output" variability="continuous" unit="m"/>
    <Float64 name="shaft.theta_x" valueReference="9" description="Rotor tilt about x (dy/dz = -theta_x)." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="shaft.theta_y" valueReference="10" description="Rotor tilt about y (dx/dz = theta_y)." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="speed" valueReference="11" description="Mechanical rotor speed (a state of the flexible-rim and rigid4dof models; imposed for the tilting_pad_rig)." causality="output" variability="continuous" unit="rad/s"/>
    <Float64 name="angle" valueReference="12" description="Hub (rotor) angle from the stator x axis, unwrapped; d(angle)/dt = speed." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="load_angle" valueReference="13" description="Electrical load angle [rad el.]: the rotor&apos;s q-axis (pole pairs times the mean lead of the pole faces) ahead of the grid voltage phasor, electrical.x_grid included, in (-pi, pi] (positive when generating; 0 for models without a speed state)." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="bearing.Fx" valueReference="14" description="Total guide-bearing reaction on the rotor, x." causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing.Fy" valueReference="15" description="Total guide-bearing reaction on the rotor, y." causality="output" variability="continuous" unit="N"/>
    <Float64 name="ump.Fx" valueReference="16" description="Unbalanced magnetic pull on the rotor, x." causality="output" variability="continuous" unit="N"/>
    <Float64 name="ump.Fy" valueReference="17" description="Unbalanced magnetic pull on the rotor, y." causality="output" variability="continuous" unit="N"/>
    <Float64 name="airgap.min" valueReference="18" description="Smallest rotor-to-stator air gap (rigid model: at the upper or lower pole edge)." causality="output" variability="continuous" unit="m"/>
    <Float64 name="airgap.min_angle" valueReference="19" description="Stator-frame angle where the air gap is smallest." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="rim.expansion" valueReference="20" description="Mean radial displacement of the rim nodes relative to the hub centre (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m"/>
    <Float64 name="rim.ovality" valueReference="21" description="Amplitude of the n = 2 Fourier component of the rim nodes&apos; radial displacement (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m"/>
    <Float64 name="pole.dr" valueReference="22" description="Radial displacement of the rim node of pole probe_pole, from the hub centre (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m"/>
    <Float64 name="pole.dalpha" valueReference="23" description="Tangential displacement of the rim node of pole probe_pole relative to the stator field: relative to the hub plus rim.radius times the hub&apos;s lead on the field, reduced to one pole pitch (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m"/>
    <Float64 name="T_el" valueReference="24" description="Electrical torque from the tangential magnetic forces on the poles, braking the rotor when positive (0 with the breaker open; 0 for the tilting_pad_rig)." causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="P_el" valueReference="25" description="Active electrical power delivered to the grid (0 with the breaker open): salient_pole, the terminal power of the salient-pole model; paper_b, T_el * speed." causality="output" variability="continuous" unit="W"/>
    <Float64 name="Q_el" valueReference="26" description="Reactive power at the terminals, positive when supplied (over-excited) (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="var"/>
    <Float64 name="V_t" valueReference="27" description="Terminal voltage [pu of electrical.rated_voltage]; with the stator open the speed voltage (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="I_t" valueReference="28" description="Stator current [pu of the rated current] (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="E_fd" valueReference="29" description="Field voltage E_fd = excitation * init.E_fd [pu, air-gap-line base: 1 pu gives 1 pu open-circuit voltage unsaturated] (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="E_q" valueReference="30" description="Unsaturated emf behind x_d, the E_q of the phasor diagram [pu] (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="field_current" valueReference="31" description="Field current X_ad*I_fd [pu, air-gap-line base] (salient_pole; 0 for paper_b)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="bearing.upper.Fx" valueReference="32" description="Upper guide-bearing (a) reaction on the rotor, x." causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing.upper.Fy" valueReference="33" description="Upper guide-bearing (a) reaction on the rotor, y." causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing.upper.eccentricity" valueReference="34" description="Upper journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings, which have no clearance)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="bearing.upper.load_angle" valueReference="35" description="Direction of the upper journal displacement from +x (pegs of pad k at first_pivot + 2 pi k / N)." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="bearing.lower.Fx" valueReference="36" description="Lower guide-bearing (b) reaction on the rotor, x." causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing.lower.Fy" valueReference="37" description="Lower guide-bearing (b) reaction on the rotor, y." causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing.lower.eccentricity" valueReference="38" description="Lower journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="bearing.lower.load_angle" valueReference="39" description="Direction of the lower journal displacement from +x." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="init.E_fd" valueReference="40" description="Field voltage E_fd,0 of the start [pu, air-gap-line base] (salient_pole; 0 for paper_b): the steady field for T_hyd, init.V_t and V_grid at the start divided by the start&apos;s excitation, so that E_fd = excitation * init.E_fd." causality="calculatedParameter" variability="fixed" unit="1"/>
    <String name="machine" valueReference="41" description="Machine: a preset name (prototype, paper_b, prototype_tilting_pad, krangfors_g2, krangfors_g2_shapes, paper_a_rig) or the path of a machine file (TOML; absolute, or relative to the FMU resources). Explicitly set parameters override it." causality="structuralParameter" variability="fixed">
      <Start value="prototype"/>
    </String>
    <Float64 name="solver.max_step" valueReference="42" description="Largest internal time step; each communication step is split into equal sub-steps no longer than this." causality="parameter" variability="fixed" unit="s" min="1e-7" max="1.0" start="0.001"/>
    <Float64 name="solver.rho_inf" valueReference="43" description="Spectral radius at infinity of the generalized-alpha integrator (1: no numerical dissipation)." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.9"/>
    <Boolean name="init.steady_state" valueReference="44" description="Start at the steady periodic (unbalance) response instead of at rest." causality="parameter" variability="fixed" start="true"/>
    <Float64 name="init.speed" valueReference="45" description="Initial rotor speed when the breaker is open at initialisation (0: standstill). With the breaker closed the machine starts synchronised at its operating point (speed 4*pi*f_grid/n); the tilting_pad_rig turns at its imposed rig.speed." causality="parameter" variability="fixed" unit="rad/s" min="0.0" max="10000.0" start="0.0"/>
    <Boolean name="solver.extrapolate_inputs" valueReference="46" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed" start="true"/>
    <Float64 name="rotor.mass" valueReference="47" description="Rotor mass m_r without the pole ring (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="kg" min="1.0" max="100000000.0" start="98165.0"/>
    <Float64 name="rotor.J_d" valueReference="48" description="Diametral moment of inertia J_d of the rotor about its centre (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="kg.m2" min="1e-6" max="10000000000.0" start="226380.0"/>
    <Float64 name="rotor.J_p" valueReference="49" description="Polar moment of inertia J_p of the rotor (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="kg.m2" min="0.0" max="10000000000.0" start="430000.0"/>
    <Float64 name="rotor.radius" valueReference="50" description="Rotor (pole face) radius (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="m" min="0.01" max="50.0" start="2.7625"/>
    <UInt64 name="pole.count" valueReference="51" description="Number of poles n; mechanical speed = 4*pi*f_grid/n." causality="structuralParameter" variability="fixed" min="2" max="416" start="52"/>
    <Float64 name="pole.ring_mass" valueReference="52" description="Total mass m_p of the pole ring (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="kg" min="0.0" max="100000000.0" start="0.0"/>
    <Float64 name="pole.offset" valueReference="53" description="Axial offset l of the pole-ring centre above the rotor centre (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="pole.height" valueReference="54" description="Axial height h of the poles (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="m" min="0.001" max="20.0" start="1.18"/>
    <Float64 name="shaft.length" valueReference="55" description="Shaft length L between the guide bearings (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="m" min="0.001" max="100.0" start="4.7"/>
    <Float64 name="shaft.E" valueReference="56" description="Young&apos;s modulus E of the shaft (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="Pa" min="1000000.0" max="10000000000000.0" start="200000000000.0"/>
    <Float64 name="shaft.I" valueReference="57" description="Area moment of inertia I of the shaft (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="m4" min="1e-12" max="100.0" start="0.0045"/>
    <Float64 name="shaft.alpha" valueReference="58" description="Rotor position: distance from the upper bearing a as a fraction of L (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="1" min="0.01" max="0.99" start="0.32"/>
    <Float64 name="bearing.k_a" valueReference="59" description="Stiffness of the upper guide bearing a (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="10000000000000.0" start="165000000.0"/>
    <Float64 name="bearing.k_b" valueReference="60" description="Stiffness of the lower guide bearing b (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="10000000000000.0" start="165000000.0"/>
    <Float64 name="bearing.c_a" valueReference="61" description="Damping of the upper guide bearing a (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1000000000000.0" start="230000.0"/>
    <Float64 name="bearing.c_b" valueReference="62" description="Damping of the lower guide bearing b (rigid 4-DOF model)." causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1000000000000.0" start="230000.0"/>
    <Float64 name="stator.radius" valueReference="63" description="Stator bore radius; nominal air gap = stator.radius - rotor.radius." causality="parameter" variability="fixed" unit="m" min="0.01" max="50.0" start="4.636"/>
    <Float64 name="magnetic.k_m" valueReference="64" description="Total magnetic (negative) stiffness k_m at excitation 1: -1 = derived from magnetic.flux_density (Behrend, default); &gt;= 0 overrides the linear law (0 = none)." causality="parameter" variability="fixed" unit="N/m" min="-1.0" max="1000000000000.0" start="-1.0"/>
    <Float64 name="unbalance.mass" valueReference="65" description="Unbalance mass m_u (force m_u*r*omega^2; the mass is counted in the rotor mass)." causality="parameter" variability="fixed" unit="kg" min="0.0" max="100000000.0" start="0.0"/>
    <Float64 name="unbalance.radius" valueReference="66" description="Radius r of the unbalance mass." causality="parameter" variability="fixed" unit="m" min="0.0" max="50.0" start="0.0"/>
    <Float64 name="unbalance.angle" valueReference="67" description="Angular position of the unbalance on the rotor at rotor angle 0." causality="parameter" variability="fixed" unit="rad" min="-7.0" max="7.0" start="0.0"/>
    <Float64 name="magnetic.k_tangential" valueReference="68" description="Tangential (synchronising) magnetic stiffness k_mt per pole at excitation 1, on the pole-face tangential displacement." causality="parameter" variability="fixed" unit="N/m" min="0.0" max="1000000000000.0" start="8750000.0"/>
    <Float64 name="magnetic.c_tangential" valueReference="69" description="Tangential magnetic (damper-winding) damping per pole at excitation 1." causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Int64 name="magnetic.torque_law" valueReference="70" description="Torque-angle characteristic of the tangential magnetic force: 0 linear (k_tangential times the pole&apos;s lead on the stator field, Paper B), 1 sinusoidal (same slope at zero load angle, pull-out torque K_s/p)." causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Enumeration name="bearing.model" valueReference="71" description="Guide bearings: 0 linear (rigid machine: bearing.k_a, c_a, k_b, c_b; flexible rim: bearing.k, bearing.c), 1 tilting-pad (bearing.upper.*, bearing.lower.*; rigid machine on journal DOFs, flexible rim on the hub)." causality="parameter" variability="fixed" declaredType="BearingModel" min="0" max="1" start="0"/>
    <Float64 name="bearing.journal_mass" valueReference="72" description="Shaft mass lumped at each journal when the bearings are tilting-pad (the 4-DOF shaft is massless; keeps the journal equations an ODE)." causality="parameter" variability="fixed" unit="kg" min="1e-6" max="100000000.0" start="100.0"/>
    <Float64 name="bearing.upper.diameter" valueReference="73" description="Journal diameter D of the upper tilting-pad bearing." causality="parameter" variability="fixed" unit="m" min="0.001" max="20.0" start="0.05"/>
    <Float64 name="bearing.upper.length" valueReference="74" description="Pad axial length L of the upper tilting-pad bearing." causality="parameter" variability="fixed" unit="m" min="0.0001" max="10.0" start="0.02"/>
    <UInt64 name="bearing.upper.pads" valueReference="75" description="Number of pads N of the upper tilting-pad bearing (pegs equally spaced)." causality="structuralParameter" variability="fixed" min="1" max="32" start="8"/>
    <Float64 name="bearing.upper.pad_arc" valueReference="76" description="Pad arc of the upper tilting-pad bearing (Paper A: 25.9 deg)." causality="parameter" variability="fixed" unit="rad" min="0.01" max="6.283185307179586" start="0.45204"/>
    <Float64 name="bearing.upper.pivot_offset" valueReference="77" description="Pivot offset (fraction of the arc from the leading edge) of the upper bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.6"/>
    <Float64 name="bearing.upper.preload" valueReference="78" description="Preload m = 1 - c_b/c_p of the upper bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.95" start="0.18"/>
    <Float64 name="bearing.upper.clearance" valueReference="79" description="Radial bearing (pivot-circle) clearance c_b of the upper bearing." causality="parameter" variability="fixed" unit="m" min="1e-7" max="0.1" start="0.00013"/>
    <Float64 name="bearing.upper.viscosity" valueReference="80" description="Oil dynamic viscosity (isoviscous film) of the upper bearing." causality="parameter" variability="fixed" unit="Pa.s" min="1e-5" max="10.0" start="0.028"/>
    <Float64 name="bearing.upper.first_pivot" valueReference="81" description="Angle of the first peg from +x of the upper bearing." causality="parameter" variability="fixed" unit="rad" min="-7.0" max="7.0" start="0.0"/>
    <Int64 name="bearing.upper.coefficient_source" valueReference="82" description="k^max/k^min(eps) of the upper bearing: 0 pad solver tables, 1 exponential fits of them." causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int64 name="bearing.upper.load_angle_model" valueReference="83" description="Load-angle dependence of the upper bearing: 0 periodic (Paper A eqs. 1-8), 1 constant at k^max, 2 constant at k^min." causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Boolean name="bearing.upper.cross_stiffness" valueReference="84" description="Keep the cross-coupled stiffness of the upper bearing." causality="parameter" variability="fixed" start="true"/>
    <Boolean name="bearing.upper.cross_damping" valueReference="85" description="Keep the cross-coupled damping of the upper bearing." causality="parameter" variability="fixed" start="true"/>
    <Boolean name="bearing.upper.secant_damping" valueReference="86" description="Apply the secant average [PaperA, eq. 10] to the damping of the upper bearing too (default: stiffness only)." causality="parameter" variability="fixed" start="false"/>
    <Float64 name="bearing.upper.reduction_ratio" valueReference="87" description="Frequency of Lund&apos;s pad reduction over the speed (1 synchronous, 0 static) for the upper bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="10.0" start="1.0"/>
    <Int64 name="bearing.upper.cavitation" valueReference="88" description="Cavitation model of the upper bearing&apos;s pad solver: 0 Reynolds condition, 1 Guembel (half-Sommerfeld)." causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int64 name="bearing.upper.mesh_theta" valueReference="89" description="Pad solver intervals along the arc, upper bearing." causality="parameter" variability="fixed" min="4" max="400" start="40"/>
    <Int64 name="bearing.upper.mesh_z" valueReference="90" description="Pad solver intervals over the half length, upper bearing." causality="parameter" variability="fixed" min="1" max="200" start="12"/>
    <Float64 name="bearing.upper.map_eps_max" valueReference="91" description="Largest eccentricity ratio of the coefficient map, upper bearing." causality="parameter" variability="fixed" unit="1" min="0.1" max="0.99" start="0.95"/>
    <Int64 name="bearing.upper.map_n_eps" valueReference="92" description="Eccentricities in the coefficient map, upper bearing." causality="parameter" variability="fixed" min="4" max="200" start="20"/>
    <Int64 name="bearing.upper.map_n_alpha" valueReference="93" description="Load angles per pad pitch in the coefficient map, upper bearing." causality="parameter" variability="fixed" min="3" max="200" start="16"/>
    <Float64 name="bearing.lower.diameter" valueReference="94" description="Journal diameter D of the lower tilting-pad bearing." causality="parameter" variability="fixed" unit="m" min="0.001" max="20.0" start="0.05"/>
    <Float64 name="bearing.lower.length" valueReference="95" description="Pad axial length L of the lower tilting-pad bearing." causality="parameter" variability="fixed" unit="m" min="0.0001" max="10.0" start="0.02"/>
    <UInt64 name="bearing.lower.pads" valueReference="96" description="Number of pads N of the lower tilting-pad bearing (pegs equally spaced)." causality="structuralParameter" variability="fixed" min="1" max="32" start="8"/>
    <Float64 name="bearing.lower.pad_arc" valueReference="97" description="Pad arc of the lower tilting-pad bearing (Paper A: 25.9 deg)." causality="parameter" variability="fixed" unit="rad" min="0.01" max="6.283185307179586" start="0.45204"/>
    <Float64 name="bearing.lower.pivot_offset" valueReference="98" description="Pivot offset (fraction of the arc from the leading edge) of the lower bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.6"/>
    <Float64 name="bearing.lower.preload" valueReference="99" description="Preload m = 1 - c_b/c_p of the lower bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.95" start="0.18"/>
    <Float64 name="bearing.lower.clearance" valueReference="100" description="Radial bearing (pivot-circle) clearance c_b of the lower bearing." causality="parameter" variability="fixed" unit="m" min="1e-7" max="0.1" start="0.00013"/>
    <Float64 name="bearing.lower.viscosity" valueReference="101" description="Oil dynamic viscosity (isoviscous film) of the lower bearing." causality="parameter" variability="fixed" unit="Pa.s" min="1e-5" max="10.0" start="0.028"/>
    <Float64 name="bearing.lower.first_pivot" valueReference="102" description="Angle of the first peg from +x of the lower bearing." causality="parameter" variability="fixed" unit="rad" min="-7.0" max="7.0" start="0.0"/>
    <Int64 name="bearing.lower.coefficient_source" valueReference="103" description="k^max/k^min(eps) of the lower bearing: 0 pad solver tables, 1 exponential fits of them." causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int64 name="bearing.lower.load_angle_model" valueReference="104" description="Load-angle dependence of the lower bearing: 0 periodic (Paper A eqs. 1-8), 1 constant at k^max, 2 constant at k^min." causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Boolean name="bearing.lower.cross_stiffness" valueReference="105" description="Keep the cross-coupled stiffness of the lower bearing." causality="parameter" variability="fixed" start="true"/>
    <Boolean name="bearing.lower.cross_damping" valueReference="106" description="Keep the cross-coupled damping of the lower bearing." causality="parameter" variability="fixed" start="true"/>
    <Boolean name="bearing.lower.secant_damping" valueReference="107" description="Apply the secant average [PaperA, eq. 10] to the damping of the lower bearing too (default: stiffness only)." causality="parameter" variability="fixed" start="false"/>
    <Float64 name="bearing.lower.reduction_ratio" valueReference="108" description="Frequency of Lund&apos;s pad reduction over the speed (1 synchronous, 0 static) for the lower bearing." causality="parameter" variability="fixed" unit="1" min="0.0" max="10.0" start="1.0"/>
    <Int64 name="bearing.lower.cavitation" valueReference="109" description="Cavitation model of the lower bearing&apos;s pad solver: 0 Reynolds condition, 1 Guembel (half-Sommerfeld)." causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int64 name="bearing.lower.mesh_theta" valueReference="110" description="Pad solver intervals along the arc, lower bearing." causality="parameter" variability="fixed" min="4" max="400" start="40"/>
    <Int64 name="bearing.lower.mesh_z" valueReference="111" description="Pad solver intervals over the half length, lower bearing." causality="parameter" variability="fixed" min="1" max="200" start="12"/>
    <Float64 name="bearing.lower.map_eps_max" valueReference="112" description="Largest eccentricity ratio of the coefficient map, lower bearing." causality="parameter" variability="fixed" unit="1" min="0.1" max="0.99" start="0.95"/>
    <Int64 name="bearing.lower.map_n_eps" valueReference="113" description="Eccentricities in the coefficient map, lower bearing." causality="parameter" variability="fixed" min="4" max="200" start="20"/>
    <Int64 name="bearing.lower.map_n_alpha" valueReference="114" description="Load angles per pad pitch in the coefficient map, lower bearing." causality="parameter" variability="fixed" min="3" max="200" start="16"/>
    <Enumeration name="magnetic.model" valueReference="115" description="Magnetic pull model: 0 = linear per-pole law, 1 = maxwell (normal Maxwell stress of the fundamental air-gap field, nonlinear; rigid machine: B0 = magnetic.flux_density, flexible rim: B0 derived from magnetic.k_radial, preload checked)." causality="parameter" variability="fixed" declaredType="MagneticModel" min="0" max="1" start="0"/>
    <Float64 name="magnetic.flux_density" valueReference="116" description="Amplitude B0 [T] of the fundamental air-gap flux density at the nominal gap and excitation 1; the source of truth of the magnetic stiffness." causality="parameter" variability="fixed" unit="T" min="0.0" max="5.0" start="0.5"/>
    <Float64 name="magnetic.saturation" valueReference="117" description="Maxwell model: limit [T] of the local flux-density amplitude (0 = no saturation)." causality="parameter" variability="fixed" unit="T" min="0.0" max="10.0" start="0.0"/>
    <Int64 name="magnetic.points_per_pole" valueReference="118" description="Maxwell model: integration points per pole around the circumference (midpoint rule; 8 give the shape loads to ~1e-6, docs/magnetics.md)." causality="parameter" variability="fixed" min="1" max="4000" start="8"/>
    <Int64 name="magnetic.axial_points" valueReference="119" description="Maxwell model: Gauss-Legendre points over the pole height." causality="parameter" variability="fixed" min="1" max="16" start="4"/>
    <Float64 name="shape.scale" valueReference="120" description="Factor on the machine file&apos;s rotor and stator shape deviations (0 = perfectly round)." causality="parameter" variability="fixed" unit="1" min="0.0" max="10000.0" start="1.0"/>
    <Enumeration name="shape.case" valueReference="121" description="How the upper/lower shapes act: 0 = two shapes (each edge its own), 1 = mean shape on both edges, 2 = upper edge carries upper+lower, lower edge none." causality="parameter" variability="fixed" declaredType="ShapeCase" min="0" max="2" start="0"/>
    <Float64 name="shape.lever_ratio" valueReference="122" description="Linear model: lever l_s/h of the upper and lower shape forces about the pole-ring centre (thesis: 1/3)." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.5" start="0.3333333333333333"/>
    <Enumeration name="electrical.model" valueReference="123" description="Electrical machine model: 0 = paper_b (tangential pole force k_tangential/c_tangential and magnetic.torque_law, as Paper B), 1 = salient_pole (two-axis salient-pole model with field and damper circuits, GENSAL / model 2.1; the paper_b parameters are then ignored)." causality="parameter" variability="fixed" declaredType="ElectricalModel" min="0" max="1" start="1"/>
    <Float64 name="electrical.rated_power" valueReference="124" description="Rated apparent power S: the per-unit power base (torque base S/rated mechanical speed)." causality="parameter" variability="fixed" unit="VA" min="1000.0" max="10000000000.0" start="111100000.0"/>
    <Float64 name="electrical.power_factor" valueReference="125" description="Rated power factor: rated active power = rated_power * power_factor." causality="parameter" variability="fixed" unit="1" min="0.5" max="1.0" start="0.9"/>
    <Float64 name="electrical.rated_voltage" valueReference="126" description="Rated stator voltage, line to line, rms: the per-unit voltage base." causality="parameter" variability="fixed" unit="V" min="100.0" max="1000000.0" start="13800.0"/>
    <Float64 name="electrical.rated_frequency" valueReference="127" description="Rated frequency: rated mechanical speed = 4*pi*f/pole.count, the base of the per-unit speed and torque." causality="parameter" variability="fixed" unit="Hz" min="1.0" max="1000.0" start="50.0"/>
    <Float64 name="electrical.x_d" valueReference="128" description="Direct-axis synchronous reactance x_d [pu]." causality="parameter" variability="fixed" unit="1" min="0.05" max="5.0" start="1.1"/>
    <Float64 name="electrical.x_q" valueReference="129" description="Quadrature-axis synchronous reactance x_q [pu]." causality="parameter" variability="fixed" unit="1" min="0.05" max="5.0" start="0.7"/>
    <Float64 name="electrical.x_d_p" valueReference="130" description="Direct-axis transient reactance x&apos;_d [pu]." causality="parameter" variability="fixed" unit="1" min="0.02" max="5.0" start="0.25"/>
    <Float64 name="electrical.x_d_pp" valueReference="131" description="Direct-axis subtransient reactance x&apos;&apos;_d [pu]." causality="parameter" variability="fixed" unit="1" min="0.01" max="5.0" start="0.2"/>
    <Float64 name="electrical.x_q_pp" valueReference="132" description="Quadrature-axis subtransient reactance x&apos;&apos;_q [pu] (GENSAL has x&apos;&apos;_q = x&apos;&apos;_d; other values give subtransient saliency)." causality="parameter" variability="fixed" unit="1" min="0.01" max="5.0" start="0.2"/>
    <Float64 name="electrical.x_l" valueReference="133" description="Stator leakage reactance x_l [pu] (below x&apos;&apos;_d and x&apos;&apos;_q)." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.15"/>
    <Float64 name="electrical.T_d0_p" valueReference="134" description="Direct-axis transient open-circuit time constant T&apos;_d0 (field circuit)." causality="parameter" variability="fixed" unit="s" min="0.05" max="50.0" start="5.0"/>
    <Float64 name="electrical.T_d0_pp" valueReference="135" description="Direct-axis subtransient open-circuit time constant T&apos;&apos;_d0 (d-axis damper)." causality="parameter" variability="fixed" unit="s" min="0.001" max="2.0" start="0.05"/>
    <Float64 name="electrical.T_q0_pp" valueReference="136" description="Quadrature-axis subtransient open-circuit time constant T&apos;&apos;_q0 (q-axis damper)." causality="parameter" variability="fixed" unit="s" min="0.001" max="2.0" start="0.1"/>
    <Float64 name="electrical.r_a" valueReference="137" description="Stator (armature) resistance r_a [pu]." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.2" start="0.002"/>
    <Float64 name="electrical.S_1_0" valueReference="138" description="Saturation factor S(1.0) of the quadratic GENSAL saturation function at E&apos;_q = 1.0 pu (0 with S_1_2 = 0: no saturation)." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="electrical.S_1_2" valueReference="139" description="Saturation factor S(1.2) at E&apos;_q = 1.2 pu (larger than S_1_0)." causality="parameter" variability="fixed" unit="1" min="0.0" max="5.0" start="0.3"/>
    <Float64 name="electrical.x_grid" valueReference="140" description="Reactance [pu on the machine base] between the terminals and the grid voltage V_grid: the step-up transformer (typically 0.10-0.15), plus any line." causality="parameter" variability="fixed" unit="1" min="0.0" max="2.0" start="0.15"/>
    <Float64 name="init.V_t" valueReference="141" description="Terminal voltage [pu] of the steady start; with T_hyd and V_grid it fixes the start&apos;s reactive power and the field voltage init.E_fd (not used when electrical.x_grid = 0: the terminals are then the grid bus)." causality="parameter" variability="fixed" unit="1" min="0.5" max="1.5" start="1.0"/>
    <Boolean name="grid.use_angle" valueReference="142" description="Take the grid voltage angle from the input grid.angle [rad, electrical] instead of integrating f_grid." causality="parameter" variability="fixed" start="false"/>
    <Float64 name="rotor.runaway_speed" valueReference="143" description="Runaway speed of the unit (load lost, gates open), for the separation margins of the critical speeds (campbell); 0: assumed 2 times the running speed 4*pi*f_grid/n (Francis units; Kaplan and bulb units reach 2.5-3 times). Not used by the time-domain model." causality="parameter" variability="fixed" unit="rad/s" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="rig.rotor_mass" valueReference="144" description="Rotor mass m of the Paper A rig (shaft and disc)." causality="parameter" variability="fixed" unit="kg" min="0.001" max="1000000.0" start="12.0"/>
    <Float64 name="rig.J_d" valueReference="145" description="Diametral moment of inertia of the rig rotor about its centre of mass." causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" max="1000000.0" start="0.1685"/>
    <Float64 name="rig.J_p" valueReference="146" description="Polar moment of inertia of the rig rotor." causality="parameter" variability="fixed" unit="kg.m2" min="0.0" max="1000000.0" start="0.01772"/>
    <Float64 name="rig.bearing_span" valueReference="147" description="Distance between the upper and lower guide bearings (disc midway)." causality="parameter" variability="fixed" unit="m" min="0.001" max="100.0" start="0.45"/>
    <Float64 name="rig.bracket_stiffness" valueReference="148" description="Bracket stiffness of each bearing housing, x and y (Paper A: 500 MN/m)." causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="10000000000000.0" start="500000000.0"/>
    <Float64 name="rig.housing_mass" valueReference="149" description="Mass of each bearing housing on its bracket (Paper A: massless; assumption)." causality="parameter" variability="fixed" unit="kg" min="0.0001" max="100000.0" start="0.5"/>
    <Float64 name="rig.speed" valueReference="150" description="Rig rotor speed (Paper A: 1500, 1750, 2000 rpm); the input f_grid is not used by the rig." causality="parameter" variability="fixed" unit="rad/s" min="0.0" max="5000.0" start="157.07963267948966"/>
    <Int64 name="rig.steps_per_revolution" valueReference="151" description="Sub-steps are no longer than one revolution over this (resolves the N-pad harmonics)." causality="parameter" variability="fixed" min="16" max="100000" start="480"/>
    <Float64 name="rim.radius" valueReference="152" description="Mean (centreline) radius R of the rim (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="0.1" max="50.0" start="4.04"/>
    <Float64 name="rim.depth" valueReference="153" description="Radial depth b of the rectangular rim section (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="0.001" max="10.0" start="0.58"/>
    <Float64 name="rim.height" valueReference="154" description="Axial height a of the rectangular rim section (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="0.001" max="20.0" start="1.6"/>
    <Float64 name="rim.density" valueReference="155" description="Density of the rim (flexible-rim model)." causality="parameter" variability="fixed" unit="kg/m3" min="1.0" max="100000.0" start="7900.0"/>
    <Float64 name="rim.E" valueReference="156" description="Young&apos;s modulus of the rim (flexible-rim model)." causality="parameter" variability="fixed" unit="Pa" min="1000000.0" max="10000000000000.0" start="210000000000.0"/>
    <Float64 name="rim.poisson" valueReference="157" description="Poisson&apos;s ratio of the rim; G = E/(2(1+nu)) (flexible-rim model)." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.499" start="0.3"/>
    <Float64 name="rim.shear_coefficient" valueReference="158" description="Timoshenko shear coefficient k_s of the rim section (5/6: rectangle; Cowper: 10(1+nu)/(12+11nu))." causality="parameter" variability="fixed" unit="1" min="0.01" max="10.0" start="0.8333333333333334"/>
    <Int64 name="rim.elements_per_pole" valueReference="159" description="Curved-beam elements per pole pitch (internal nodes kept as DOFs); 0: automatic, the fewest giving the ring at least 52 elements (rim::RING_MIN_ELEMENTS)." causality="parameter" variability="fixed" min="0" max="16" start="0"/>
    <Boolean name="rim.geometric_stiffening" valueReference="160" description="Second-order terms of the steady spinning state: rim hoop-tension stiffness, centrifugal pendulum of the offset poles, central magnetic pull." causality="parameter" variability="fixed" start="true"/>
    <Boolean name="rim.paper_k_extra" valueReference="161" description="Paper-compatibility: add Paper B&apos;s K_extra ([PaperB, eq. 7]) to every rim element (double-counts u/R; off by default)." causality="parameter" variability="fixed" start="false"/>
    <Float64 name="rim.structural_damping" valueReference="162" description="Stiffness-proportional structural damping coefficient beta: C_s = beta (K_rim + K_plates)." causality="parameter" variability="fixed" unit="s" min="0.0" max="1.0" start="0.0001"/>
    <Float64 name="hub.mass" valueReference="163" description="Mass m_R of the hub (shaft and spider) (flexible-rim model)." causality="parameter" variability="fixed" unit="kg" min="1.0" max="1000000000.0" start="154900.0"/>
    <Float64 name="hub.J" valueReference="164" description="Polar moment of inertia J_R of the hub (flexible-rim model)." causality="parameter" variability="fixed" unit="kg.m2" min="0.0" max="1000000000000.0" start="1089200.0"/>
    <Float64 name="pole.mass" valueReference="165" description="Mass m_p of one pole (flexible-rim model)." causality="parameter" variability="fixed" unit="kg" min="0.0" max="10000000.0" start="1600.0"/>
    <Float64 name="pole.radial_offset" valueReference="166" description="Radial distance d_p from the rim centreline to the pole&apos;s centre of mass (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="0.0" max="10.0" start="0.431"/>
    <Float64 name="pole.face_radius" valueReference="167" description="Radius R_p of the pole face (flexible-rim model); nominal air gap = stator.radius - pole.face_radius." causality="parameter" variability="fixed" unit="m" min="0.1" max="50.0" start="4.611"/>
    <Float64 name="pole.J" valueReference="168" description="Moment of inertia J_p of one pole about its centre (axial axis) (flexible-rim model)." causality="parameter" variability="fixed" unit="kg.m2" min="0.0" max="100000000.0" start="49.37"/>
    <Int64 name="plates.count" valueReference="169" description="Number of rim-to-spider connection plates, evenly spaced on pole nodes starting at pole 1." causality="parameter" variability="fixed" min="0" max="200" start="13"/>
    <Float64 name="plates.k_radial" valueReference="170" description="Radial stiffness k_delta of one connection plate." causality="parameter" variability="fixed" unit="N/m" min="0.0" max="100000000000000.0" start="70500000.0"/>
    <Float64 name="plates.k_tangential" valueReference="171" description="Tangential stiffness k_t of one connection plate." causality="parameter" variability="fixed" unit="N/m" min="0.0" max="100000000000000.0" start="28200000000.0"/>
    <Float64 name="bearing.k" valueReference="172" description="Isotropic stiffness of the (lumped) guide bearing (flexible-rim model)." causality="parameter" variability="fixed" unit="N/m" min="0.0" max="100000000000000.0" start="3160000000.0"/>
    <Float64 name="bearing.c" valueReference="173" description="Isotropic damping of the (lumped) guide bearing (flexible-rim model)." causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="10000000000000.0" start="412000000.0"/>
    <Float64 name="stator.eccentricity_x" valueReference="174" description="Static eccentricity: bearing (rotor) centre offset from the stator centre, x (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="-0.1" max="0.1" start="0.0"/>
    <Float64 name="stator.eccentricity_y" valueReference="175" description="Static eccentricity: bearing (rotor) centre offset from the stator centre, y (flexible-rim model)." causality="parameter" variability="fixed" unit="m" min="-0.1" max="0.1" start="0.0"/>
    <Float64 name="magnetic.k_radial" valueReference="176" description="Radial magnetic stiffness k_m_delta per pole at excitation 1: F_r = k*gap + preload (negative: the pull grows as the gap closes)." causality="parameter" variability="fixed" unit="N/m" min="-1000000000000.0" max="1000000000000.0" start="-16700000.0"/>
    <Float64 name="magnetic.preload" valueReference="177" description="Preload factor F_pre per pole at excitation 1 (radial force at zero gap of the linear law)." causality="parameter" variability="fixed" unit="N" min="-1000000000.0" max="1000000000.0" start="627000.0"/>
    <Boolean name="unbalance.on_pole" valueReference="178" description="Flexible-rim model: add the unbalance mass to the pole nearest unbalance.angle (at the pole centre) instead of applying the force m_u r omega^2 on the hub." causality="parameter" variability="fixed" start="false"/>
    <Int64 name="probe_pole" valueReference="179" description="Pole (1-based) whose displacements are output as pole.dr and pole.dalpha." causality="parameter" variability="fixed" min="1" max="200" start="1"/>
    <Enumeration name="rim.reduction" valueReference="180" description="Flexible rim: 0 = none (every ring DOF), 1 = modal (the ring on rim.modes fixed-interface modes with static correction, the hub translations, rotor lead and electrical states physical; the state holds the reduced coordinates, every pole law is evaluated on the pole displacements reconstructed from them and projected back; docs/models.md#rim-reduction)." causality="parameter" variability="fixed" declaredType="RimReduction" min="0" max="1" start="0"/>
    <Int64 name="rim.modes" valueReference="181" description="Fixed-interface ring modes kept with rim.reduction = modal (the lowest at the reference speed; the static corrections come on top)." causality="parameter" variability="fixed" min="1" max="1200" start="14"/>
    <Float64 name="poles.dr" valueReference="182" description="Radial displacement of the rim node of each pole (pole 1 first), from the hub centre (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m">
      <Dimension valueReference="51"/>
    </Float64>
    <Float64 name="poles.dalpha" valueReference="183" description="Tangential displacement of the rim node of each pole relative to the stator field, as pole.dalpha (flexible-rim model; 0 otherwise)." causality="output" variability="continuous" unit="m">
      <Dimension valueReference="51"/>
    </Float64>
    <Float64 name="poles.Fr" valueReference="184" description="Radial magnetic force on each pole, outward positive: flexible-rim model, the pole forces whose vector sum is ump.Fx/ump.Fy; rigid 4-DOF model, the pole forces of the active magnetic law (linear: preload plus pole stiffness times the gap reduction at the pole; maxwell: Maxwell stress over the pole, summed over its height); 0 for the tilting-pad rig." causality="output" variability="continuous" unit="N">
      <Dimension valueReference="51"/>
    </Float64>
    <Float64 name="poles.Ft" valueReference="185" description="Tangential magnetic force on each pole, in the direction of rotation (flexible-rim model; -pole_face_radius times their sum is T_el; 0 otherwise)." causality="output" variability="continuous" unit="N">
      <Dimension valueReference="51"/>
    </Float64>
    <Float64 name="airgap.poles" valueReference="186" description="Air gap at each pole face (flexible-rim model; its minimum is airgap.min; 0 otherwise)." causality="output" variability="continuous" unit="m">
      <Dimension valueReference="51"/>
    </Float64>
    <Float64 name="bearing.upper.pad_force" valueReference="187" description="Film force on each pad of the upper tilting-pad bearing (pad k at first_pivot + 2 pi k/pads): the magnitude of the pad solver&apos;s static pad force, the load on its pivot, interpolated from the coefficient map at the journal&apos;s eccentricity and load angle (quasi-static: no squeeze film, pads at their tilt equilibrium); 0 with linear bearings or user coefficient tables." causality="output" variability="continuous" unit="N">
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="bearing.lower.pad_force" valueReference="188" description="Film force on each pad of the lower tilting-pad bearing (pad k at first_pivot + 2 pi k/pads): the magnitude of the pad solver&apos;s static pad force, the load on its pivot, interpolated from the coefficient map at the journal&apos;s eccentricity and load angle (quasi-static: no squeeze film, pads at their tilt equilibrium); 0 with linear bearings or user coefficient tables." causality="output" variability="continuous" unit="N">
      <Dimension valueReference="96"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="39"/>
    <Output valueReference="182"/>
    <Output valueReference="183"/>
    <Output valueReference="184"/>
    <Output valueReference="185"/>
    <Output valueReference="186"/>
    <Output valueReference="187"/>
    <Output valueReference="188"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
  </ModelStructure>
</fmiModelDescription>
