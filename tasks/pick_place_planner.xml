<!-- The pick-and-place of tasks/pick_place.xml with the carry planned among every
     object perception located (issue 11; `eval pick-place --motion planner`): after
     the lift, CarryPlanned plans a collision-free joint path (RRT-Connect on the
     robot's sphere model, the perceived objects as upright cylinders and the table
     as a slab) to 5 cm over the target, timed under the package's joint velocity and
     acceleration limits; Place then sets the item down. The obstacle role is every
     scene object other than the item and the target. Dialect: BehaviorTree.CPP v4. -->
<root BTCPP_format="4" main_tree_to_execute="PickPlacePlanned">
  <BehaviorTree ID="PickPlacePlanned">
    <Sequence name="pick_place_planned">
      <LoadCalibration/>
      <Perceive attempts="3"/>
      <InspectObject item="red_box" height_m="0.30"/>
      <ComputeGrasp item="red_box" place_on="green_pad" grasp_height_m="0.038" pregrasp_height_m="0.12"/>
      <Approach speed_mps="0.25" descend_speed_mps="0.06"/>
      <Grasp force_N="15" timeout_s="2"/>
      <Lift height_m="0.06"/>
      <CarryPlanned item="red_box" target="green_pad" place_height_m="0.05"/>
      <Place item="red_box" target="green_pad" gap_m="0.002"/>
      <Release timeout_s="2"/>
      <Retreat height_m="0.12" settle_s="0.5"/>
    </Sequence>
  </BehaviorTree>
</root>
