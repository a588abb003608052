<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>train/img_6_a.png</name></image>
  <annorect><x1>10</x1><y1>106</y1><x2>60</x2><y2>206</y2><silhouette><id>6</id></silhouette></annorect>
</annotation>
</annotationlist>
