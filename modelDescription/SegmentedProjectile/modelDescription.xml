<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SegmentedProjectile" guid="{gannet-SegmentedProjectile-N2-a74d4bd219774730680b91f007386a9e}" description="A 2-segment projectile with a conical nose entering water (Boom et al., Appendix B): spring-damper chain, added mass, drag and buoyancy on the nose" generationTool="gannet 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="3">
  <ModelExchange modelIdentifier="SegmentedProjectile" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SegmentedProjectile" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="U0" valueReference="1" description="impact speed; every segment at x = 0 moving down at U0 at the start time" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.001" max="100.0" start="3.1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="d" valueReference="2" description="base diameter" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="10.0" start="0.052"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="h_body" valueReference="3" description="length of the cylindrical body behind the cone" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rho" valueReference="4" description="water density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="500.0" max="15000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="g" valueReference="5" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" max="1000.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="m[1]" valueReference="6" description="mass of segment 1, the rear body, which carries the accelerometer; used when use_prototype_masses = false (starts as the 60 deg prototype's)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-6" max="1000000.0" start="0.5268"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="m[2]" valueReference="7" description="mass of segment 2, the nose; used when use_prototype_masses = false (starts as the 60 deg prototype's)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-6" max="1000000.0" start="0.06428"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k[1]" valueReference="8" description="stiffness of link 1 (segments 1 and 2)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="1000000000000.0" start="8160.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="c[1]" valueReference="9" description="damping of link 1" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="x[1]" valueReference="10" description="displacement of segment 1 since impact, down positive" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="x[2]" valueReference="11" description="displacement of segment 2 since impact, down positive" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="v[1]" valueReference="12" description="velocity of segment 1, down positive" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="v[2]" valueReference="13" description="velocity of segment 2, down positive" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="W_drag" valueReference="14" description="work against the steady drag" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="W_buoyancy" valueReference="15" description="work against buoyancy" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="W_dampers" valueReference="16" description="energy dissipated in the dampers" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="D_unsteady" valueReference="17" description="energy dissipated by the unsteady term, int 0.5 dm/dS v^2 |v| dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="der(x[1])" valueReference="18" causality="local" variability="continuous" initial="calculated">
      <Real derivative="11" unit="m/s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="der(x[2])" valueReference="19" causality="local" variability="continuous" initial="calculated">
      <Real derivative="12" unit="m/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="der(v[1])" valueReference="20" causality="local" variability="continuous" initial="calculated">
      <Real derivative="13" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="der(v[2])" valueReference="21" causality="local" variability="continuous" initial="calculated">
      <Real derivative="14" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="der(W_drag)" valueReference="22" causality="local" variability="continuous" initial="calculated">
      <Real derivative="15" unit="W"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(W_buoyancy)" valueReference="23" causality="local" variability="continuous" initial="calculated">
      <Real derivative="16" unit="W"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="der(W_dampers)" valueReference="24" causality="local" variability="continuous" initial="calculated">
      <Real derivative="17" unit="W"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="der(D_unsteady)" valueReference="25" causality="local" variability="continuous" initial="calculated">
      <Real derivative="18" unit="W"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="S" valueReference="26" description="nose depth x[N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="C_body" valueReference="27" description="m_1 f_1 / (0.5 rho A U0^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="C_nose" valueReference="28" description="(m_N f_N - L_(N-1)) / (0.5 rho A U0^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="F_hydro" valueReference="29" description="F_unsteady + F_drag + F_buoyancy, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="F_unsteady" valueReference="30" description="dm/dS v max(v, 0), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="F_drag" valueReference="31" description="0.5 rho C_ds A_b v |v|, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="F_buoyancy" valueReference="32" description="rho g V_s, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="added_mass" valueReference="33" description="added mass m_a(S)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="E_kinetic" valueReference="34" description="sum 0.5 m_i v_i^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="E_spring" valueReference="35" description="sum 0.5 k_j e_j^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="E_water" valueReference="36" description="0.5 m_a v_N^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="W_gravity" valueReference="37" description="work of gravity sum m_i g x_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="E_ledger_residual" valueReference="38" description="kinetic + spring + water + work and dissipation - E0 - W_gravity (0 for an exact solution)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="f[1]" valueReference="39" description="specific force g - a of segment 1, what an accelerometer reads" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="f[2]" valueReference="40" description="specific force g - a of segment 2, what an accelerometer reads" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="use_prototype_masses" valueReference="41" description="true: the masses of the paper's prototype for beta_deg (10 to 80 deg) and the spring its stiffness k names (8160 N/m firm, 1740 N/m soft, any other a custom 4 g spring; N = 1 rigid; N &gt; 2 a neck of 10 g segments between the prototype's body and nose, k being the links' in series); false: the masses m as given" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="use_paper_fit" valueReference="42" description="true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau as given" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="C_ds" valueReference="43" description="steady drag coefficient (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.5950747274892492"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="Lp_over_h" valueReference="44" description="peak depth over cone height (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="5e-324" start="0.9176"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="k_added_mass" valueReference="45" description="added-mass coefficient k, kappa = k tan^3(beta) (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.91792"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="tau" valueReference="46" description="decay rate of dm/dS past the peak (used when use_paper_fit = false)" causality="parameter" variability="fixed">
      <Real unit="1" min="1.0000000000000002e-6" start="1.9017999999999997"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="31" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="13 14" dependenciesKind="dependent dependent"/>
      <Unknown index="36" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="37" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="38" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="39" dependencies="11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="19" dependencies="13" dependenciesKind="dependent"/>
      <Unknown index="20" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="24" dependencies="12 14" dependenciesKind="dependent dependent"/>
      <Unknown index="25" dependencies="13 14" dependenciesKind="dependent dependent"/>
      <Unknown index="26" dependencies="12 14" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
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
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
