<?xml version="1.0" encoding="UTF-8"?>
<project id="1797490000002" name="Arm3">
  <object name="Floor"/>
  <robot name="Arm3"/>
</project>
