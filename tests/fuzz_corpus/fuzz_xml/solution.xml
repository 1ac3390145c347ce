<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <ReactiveFallback>
        <On name="on(red,target)" brick="red" support="target"/>
        <ReactiveSequence>
          <ReactiveFallback>
            <Holding name="holding(red)" brick="red"/>
            <Pick name="pick(red,table)" x="red" s="table"/>
          </ReactiveFallback>
          <Place name="place(red,target)" x="red" s="target"/>
        </ReactiveSequence>
      </ReactiveFallback>
      <Parallel success_count="1" failure_count="2">
        <HandEmpty name="hand_empty"/>
        <Pressed name="pressed(green)" brick="green"/>
      </Parallel>
      <Sequence>
        <Fallback>
          <Press name="press(green,red)" x="green" s="red"/>
        </Fallback>
      </Sequence>
    </ReactiveSequence>
  </BehaviorTree>
</root>
