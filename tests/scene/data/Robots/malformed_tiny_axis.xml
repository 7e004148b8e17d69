<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_tiny_axis">
  <joint id="2" name="A">
    <link>
      <drive type="rotation" axis="1e-200 0 0"/>
    </link>
  </joint>
</robot>
