<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>train/img_8_a.png</name></image>
  <annorect><x1>10</x1><y1>108</y1><x2>60</x2><y2>208</y2><silhouette><id>8</id></silhouette></annorect>
</annotation>
</annotationlist>
