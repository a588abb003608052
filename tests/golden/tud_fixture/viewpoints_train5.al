<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>train/img_5_a.png</name></image>
  <annorect><x1>10</x1><y1>105</y1><x2>60</x2><y2>205</y2><silhouette><id>5</id></silhouette></annorect>
</annotation>
</annotationlist>
