<?xml version="1.0" encoding="utf-8"?>
<!-- OSP interface description of CraneDriveTrain.fmu: per axis a linear mechanical port,
     force out and axis speed in (the crane's ports' counterparts), and the controller's torque
     demands. Beside the FMU as CraneDriveTrain_OspModelDescription.xml. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit kg="0" m="1" s="-1" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <!-- the trolley's wheels on the beam -->
    <LinearMechanicalPort name="trolley.port">
      <Force name="trolley.port.force">
        <Variable ref="trolley.force" unit="N"/>
      </Force>
      <LinearVelocity name="trolley.port.velocity">
        <Variable ref="trolley.speed" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- the gantry's wheels on the rails -->
    <LinearMechanicalPort name="gantry.port">
      <Force name="gantry.port.force">
        <Variable ref="gantry.force" unit="N"/>
      </Force>
      <LinearVelocity name="gantry.port.velocity">
        <Variable ref="gantry.speed" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- the drum on the rope, speed positive hoisting up -->
    <LinearMechanicalPort name="hoist.port">
      <Force name="hoist.port.force">
        <Variable ref="hoist.force" unit="N"/>
      </Force>
      <LinearVelocity name="hoist.port.velocity">
        <Variable ref="hoist.speed" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- the motor torques a controller demands -->
    <Generic name="torqueDemands">
      <Variable ref="trolley.torqueDemand" unit="N.m"/>
      <Variable ref="gantry.torqueDemand" unit="N.m"/>
      <Variable ref="hoist.torqueDemand" unit="N.m"/>
    </Generic>
  </VariableGroups>
</OspModelDescription>
