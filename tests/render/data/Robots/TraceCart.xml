<?xml version="1.0" encoding="UTF-8"?>
<robot id="5200001" name="TraceCart">
  <cuboid id="1" name="floor" size="3 3 0.02"/>
  <assembly id="2" name="floor_place" ref="1">
    <translate xyz="0 0 -0.01"/>
  </assembly>
  <render ref="2" color="lightgray"/>
  <joint id="3" name="x">
    <link>
      <drive type="translation" axis="1 0 0"/>
    </link>
    <joint id="4" name="y">
      <link>
        <drive type="translation" axis="0 1 0"/>
      </link>
      <joint id="5" name="theta">
        <link>
          <drive type="rotation" axis="0 0 1"/>
        </link>
        <cuboid id="6" name="cart" size="0.2 0.1 0.1"/>
        <assembly id="7" name="cart_place" ref="6">
          <translate xyz="0 0 0.05"/>
        </assembly>
        <render ref="7" color="steelblue"/>
        <probe id="8" name="center" position="0 0 0.01"/>
        <probe id="9" name="nose" position="0.1 0 0.01"/>
      </joint>
    </joint>
  </joint>
</robot>
