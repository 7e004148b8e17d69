﻿<?xml version="1.0" encoding="UTF-8"?>
<robot id="1" name="malformed_double_bom">
</robot>
