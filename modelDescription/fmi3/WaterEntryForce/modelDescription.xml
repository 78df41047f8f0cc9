<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="WaterEntryForce" instantiationToken="{gannet-WaterEntryForce-4acb559d9e0d2afc212a194e0fa3cd51}" description="Water-entry force law of a conical nose (Boom et al.): added mass, unsteady drag, steady drag and buoyancy at a given depth and velocity" generationTool="gannet 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="WaterEntryForce" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="WaterEntryForce" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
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
    <Float64 name="d" valueReference="1" description="base diameter" causality="parameter" variability="fixed" unit="m" min="0.001" max="10.0" start="0.052"/>
    <Float64 name="h_body" valueReference="2" description="length of the cylindrical body behind the cone" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.25"/>
    <Float64 name="rho" valueReference="3" description="water density" causality="parameter" variability="fixed" unit="kg/m3" min="500.0" max="15000.0" start="1000.0"/>
    <Float64 name="g" valueReference="4" description="gravity" causality="parameter" variability="fixed" unit="m/s2" min="0.0" max="1000.0" start="9.81"/>
    <Boolean name="use_paper_fit" valueReference="5" description="true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau as given" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="C_ds" valueReference="6" description="steady drag coefficient (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.5950747274892492"/>
    <Float64 name="Lp_over_h" valueReference="7" description="peak depth over cone height (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="5e-324" start="0.9176"/>
    <Float64 name="k_added_mass" valueReference="8" description="added-mass coefficient k, kappa = k tan^3(beta) (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.91792"/>
    <Float64 name="tau" valueReference="9" description="decay rate of dm/dS past the peak (used when use_paper_fit = false)" causality="parameter" variability="fixed" unit="1" min="1.0000000000000002e-6" start="1.9017999999999997"/>
    <Float64 name="depth" valueReference="10" description="depth S of the nose tip below the free surface, down positive" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="velocity" valueReference="11" description="dS/dt, down positive" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="acceleration" valueReference="12" description="d2S/dt2, down positive (for F_added_inertia only)" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="added_mass" valueReference="13" description="added mass m_a(S)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="dm_dS" valueReference="14" description="slope of the added mass" causality="output" variability="continuous" initial="calculated" unit="kg/m"/>
    <Float64 name="F_unsteady" valueReference="15" description="dm/dS v max(v, 0), up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_drag" valueReference="16" description="0.5 rho C_ds A_b v |v|, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_buoyancy" valueReference="17" description="rho g V_s, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_hydro" valueReference="18" description="F_unsteady + F_drag + F_buoyancy, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_added_inertia" valueReference="19" description="added_mass * acceleration, up positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_total" valueReference="20" description="F_hydro + F_added_inertia: the whole water force as an explicit force (unstable once added_mass exceeds the body's mass)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wetted_area" valueReference="21" description="projected wetted area A_b(S)" causality="output" variability="continuous" initial="calculated" unit="m2"/>
    <Float64 name="submerged_volume" valueReference="22" description="submerged volume V_s(S)" causality="output" variability="continuous" initial="calculated" unit="m3"/>
    <Float64 name="Cd" valueReference="23" description="total drag coefficient 2 dm/dS / (rho A_b) + C_ds, 0 out of the water" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="peak_depth" valueReference="24" description="depth L_p of the added-mass peak" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="time" valueReference="25" description="simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="13" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="14" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="15" dependencies="10 11" dependenciesKind="dependent dependent"/>
    <Output valueReference="16" dependencies="10 11" dependenciesKind="dependent dependent"/>
    <Output valueReference="17" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="18" dependencies="10 11" dependenciesKind="dependent dependent"/>
    <Output valueReference="19" dependencies="10 12" dependenciesKind="dependent dependent"/>
    <Output valueReference="20" dependencies="10 11 12" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="21" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="22" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="23" dependencies="10" dependenciesKind="dependent"/>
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
  </ModelStructure>
</fmiModelDescription>
