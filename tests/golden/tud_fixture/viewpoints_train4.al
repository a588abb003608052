<?xml version="1.0" encoding="utf-8"?>
<annotationlist>
<annotation>
  <image><name>train/img_4_a.png</name></image>
  <annorect><x1>10</x1><y1>104</y1><x2>60</x2><y2>204</y2><silhouette><id>4</id></silhouette></annorect>
</annotation>
</annotationlist>
