<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Control ID="ReactiveFallback">
      <Condition ID="Clear" support="red"/>
      <Action ID="Pick" x="red" s="table"/>
    </Control>
  </BehaviorTree>
</root>
