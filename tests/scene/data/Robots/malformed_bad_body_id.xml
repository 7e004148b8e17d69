<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_bad_body_id">
  <cuboid id="2.5" size="1 1 1"/>
  <render ref="2"/>
</robot>
