<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WaterEntryForce" guid="{gannet-WaterEntryForce-4acb559d9e0d2afc212a194e0fa3cd51}" description="Water-entry force law of a conical nose (Boom et al.): added mass, unsteady drag, steady drag and buoyancy at a given depth and velocity" generationTool="gannet 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="WaterEntryForce" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="WaterEntryForce" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="true"/>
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
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, state events, steps"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" tolerance="1e-7" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="beta_deg" valueReference="0" description="cone half-angle" causality="parameter" variability="fixed">
      <Real unit="deg" min="5.0" max="85.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="d" valueReference="1" description="base diameter" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="10.0" start="0.052"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="h_body" valueReference="2" description="length of the cylindrical body behind the cone" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="rho" valueReference="3" description="water density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="500.0" max="15000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="g" valueReference="4" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" max="1000.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="use_paper_fit" valueReference="5" description="true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau as given" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="C_ds" valueReference="6" description="steady drag coefficient (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.5950747274892492"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="Lp_over_h" valueReference="7" description="peak depth over cone height (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="5e-324" start="0.9176"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_added_mass" valueReference="8" description="added-mass coefficient k, kappa = k tan^3(beta) (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.91792"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tau" valueReference="9" description="decay rate of dm/dS past the peak (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="1.0000000000000002e-6" start="1.9017999999999997"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="depth" valueReference="10" description="depth S of the nose tip below the free surface, down positive" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="velocity" valueReference="11" description="dS/dt, down positive" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="acceleration" valueReference="12" description="d2S/dt2, down positive (for F_added_inertia only)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="added_mass" valueReference="13" description="added mass m_a(S)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dm_dS" valueReference="14" description="slope of the added mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="F_unsteady" valueReference="15" description="dm/dS v max(v, 0), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="F_drag" valueReference="16" description="0.5 rho C_ds A_b v |v|, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="F_buoyancy" valueReference="17" description="rho g V_s, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="F_hydro" valueReference="18" description="F_unsteady + F_drag + F_buoyancy, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="F_added_inertia" valueReference="19" description="added_mass * acceleration, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="F_total" valueReference="20" description="F_hydro + F_added_inertia: the whole water force as an explicit force (unstable once added_mass exceeds the body's mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="wetted_area" valueReference="21" description="projected wetted area A_b(S)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="submerged_volume" valueReference="22" description="submerged volume V_s(S)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="Cd" valueReference="23" description="total drag coefficient 2 dm/dS / (rho A_b) + C_ds, 0 out of the water" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="peak_depth" valueReference="24" description="depth L_p of the added-mass peak" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="16" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="17" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="20" dependencies="11 13" dependenciesKind="dependent dependent"/>
      <Unknown index="21" dependencies="11 12 13" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="11" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
