<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SegmentedProjectile" instantiationToken="{gannet-SegmentedProjectile-N2-a74d4bd219774730680b91f007386a9e}" description="A 2-segment projectile with a conical nose entering water (Boom et al., Appendix B): spring-damper chain, added mass, drag and buoyancy on the nose" generationTool="gannet 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="SegmentedProjectile" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="SegmentedProjectile" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, state events, steps"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Calls that return fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" tolerance="1e-7" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="beta_deg" valueReference="0" description="cone half-angle" causality="parameter" variability="fixed" unit="deg" min="5.0" max="85.0" start="60.0"/>
    <Float64 name="U0" valueReference="1" description="impact speed; every segment at x = 0 moving down at U0 at the start time" causality="parameter" variability="fixed" unit="m/s" min="0.001" max="100.0" start="3.1"/>
    <Float64 name="d" valueReference="2" description="base diameter" causality="parameter" variability="fixed" unit="m" min="0.001" max="10.0" start="0.052"/>
    <Float64 name="h_body" valueReference="3" description="length of the cylindrical body behind the cone" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.25"/>
    <Float64 name="rho" valueReference="4" description="water density" causality="parameter" variability="fixed" unit="kg/m3" min="500.0" max="15000.0" start="1000.0"/>
    <Float64 name="g" valueReference="5" description="gravity" causality="parameter" variability="fixed" unit="m/s2" min="0.0" max="1000.0" start="9.81"/>
    <Float64 name="m[1]" valueReference="6" description="mass of segment 1, the rear body, which carries the accelerometer; used when use_prototype_masses = false (starts as the 60 deg prototype's)" causality="parameter" variability="fixed" unit="kg" min="1e-6" max="1000000.0" start="0.5268"/>
    <Float64 name="m[2]" valueReference="7" description="mass of segment 2, the nose; used when use_prototype_masses = false (starts as the 60 deg prototype's)" causality="parameter" variability="fixed" unit="kg" min="1e-6" max="1000000.0" start="0.06428"/>
    <Float64 name="k[1]" valueReference="8" description="stiffness of link 1 (segments 1 and 2)" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="1000000000000.0" start="8160.0"/>
    <Float64 name="c[1]" valueReference="9" description="damping of link 1" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1000000000.0" start="10.0"/>
    <Float64 name="x[1]" valueReference="10" description="displacement of segment 1 since impact, down positive" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x[2]" valueReference="11" description="displacement of segment 2 since impact, down positive" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v[1]" valueReference="12" description="velocity of segment 1, down positive" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v[2]" valueReference="13" description="velocity of segment 2, down positive" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="W_drag" valueReference="14" description="work against the steady drag" causality="local" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="W_buoyancy" valueReference="15" description="work against buoyancy" causality="local" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="W_dampers" valueReference="16" description="energy dissipated in the dampers" causality="local" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="D_unsteady" valueReference="17" description="energy dissipated by the unsteady term, int 0.5 dm/dS v^2 |v| dt" causality="local" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="der(x[1])" valueReference="18" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="10"/>
    <Float64 name="der(x[2])" valueReference="19" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="11"/>
    <Float64 name="der(v[1])" valueReference="20" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="12"/>
    <Float64 name="der(v[2])" valueReference="21" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="13"/>
    <Float64 name="der(W_drag)" valueReference="22" causality="local" variability="continuous" initial="calculated" unit="W" derivative="14"/>
    <Float64 name="der(W_buoyancy)" valueReference="23" causality="local" variability="continuous" initial="calculated" unit="W" derivative="15"/>
    <Float64 name="der(W_dampers)" valueReference="24" causality="local" variability="continuous" initial="calculated" unit="W" derivative="16"/>
    <Float64 name="der(D_unsteady)" valueReference="25" causality="local" variability="continuous" initial="calculated" unit="W" derivative="17"/>
    <Float64 name="S" valueReference="26" description="nose depth x[N]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="C_body" valueReference="27" description="m_1 f_1 / (0.5 rho A U0^2)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="C_nose" valueReference="28" description="(m_N f_N - L_(N-1)) / (0.5 rho A U0^2)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="F_hydro" valueReference="29" description="F_unsteady + F_drag + F_buoyancy, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_unsteady" valueReference="30" description="dm/dS v max(v, 0), up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_drag" valueReference="31" description="0.5 rho C_ds A_b v |v|, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_buoyancy" valueReference="32" description="rho g V_s, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="added_mass" valueReference="33" description="added mass m_a(S)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="E_kinetic" valueReference="34" description="sum 0.5 m_i v_i^2" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="E_spring" valueReference="35" description="sum 0.5 k_j e_j^2" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="E_water" valueReference="36" description="0.5 m_a v_N^2" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="W_gravity" valueReference="37" description="work of gravity sum m_i g x_i" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="E_ledger_residual" valueReference="38" description="kinetic + spring + water + work and dissipation - E0 - W_gravity (0 for an exact solution)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="f[1]" valueReference="39" description="specific force g - a of segment 1, what an accelerometer reads" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="f[2]" valueReference="40" description="specific force g - a of segment 2, what an accelerometer reads" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Boolean name="use_prototype_masses" valueReference="41" description="true: the masses of the paper's prototype for beta_deg (10 to 80 deg) and the spring its stiffness k names (8160 N/m firm, 1740 N/m soft, any other a custom 4 g spring; N = 1 rigid; N &gt; 2 a neck of 10 g segments between the prototype's body and nose, k being the links' in series); false: the masses m as given" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="use_paper_fit" valueReference="42" description="true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau as given" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="C_ds" valueReference="43" description="steady drag coefficient (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.5950747274892492"/>
    <Float64 name="Lp_over_h" valueReference="44" description="peak depth over cone height (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="5e-324" start="0.9176"/>
    <Float64 name="k_added_mass" valueReference="45" description="added-mass coefficient k, kappa = k tan^3(beta) (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.91792"/>
    <Float64 name="tau" valueReference="46" description="decay rate of dm/dS past the peak (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="1.0000000000000002e-6" start="1.9017999999999997"/>
    <Float64 name="time" valueReference="47" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="event_indicator[1]" valueReference="48" description="event indicator 1 (a continuous residual, see the documentation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[2]" valueReference="49" description="event indicator 2 (a continuous residual, see the documentation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[3]" valueReference="50" description="event indicator 3 (a continuous residual, see the documentation)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="26" dependencies="11" dependenciesKind="dependent"/>
    <Output valueReference="27" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <Output valueReference="30" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <Output valueReference="31" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <Output valueReference="32" dependencies="11" dependenciesKind="dependent"/>
    <Output valueReference="33" dependencies="11" dependenciesKind="dependent"/>
    <Output valueReference="34" dependencies="12 13" dependenciesKind="dependent dependent"/>
    <Output valueReference="35" dependencies="10 11" dependenciesKind="dependent dependent"/>
    <Output valueReference="36" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <Output valueReference="37" dependencies="10 11" dependenciesKind="dependent dependent"/>
    <Output valueReference="38" dependencies="10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="18" dependencies="12" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="19" dependencies="13" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="20" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="21" dependencies="10 11 12 13" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="22" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="23" dependencies="11 13" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="24" dependencies="12 13" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="25" dependencies="11 13" dependenciesKind="dependent dependent"/>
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
    <EventIndicator valueReference="48"/>
    <EventIndicator valueReference="49"/>
    <EventIndicator valueReference="50"/>
  </ModelStructure>
</fmiModelDescription>
