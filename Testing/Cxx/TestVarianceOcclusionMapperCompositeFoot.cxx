// The foot CT through TestVarianceOcclusionMapperComposite's code: skin
// (30-60) translucent around bone (90-150). A correct picture: the four
// views of that test, the bones seen through a faint skin, darkened between
// the metatarsals and toes and where the skin folds at the ankle.

#include <string>

int vtkVarianceOcclusionRunCompositeScan(const std::string& scan, int argc, char* argv[]);

int TestVarianceOcclusionMapperCompositeFoot(int argc, char* argv[])
{
  return vtkVarianceOcclusionRunCompositeScan("foot", argc, argv);
}
