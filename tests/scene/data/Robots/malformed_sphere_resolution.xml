<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_sphere_resolution">
  <sphere id="2" radius="1" resolution="4096"/>
</robot>
