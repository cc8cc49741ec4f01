// The library's struct API, as the README shows it: plan one mesh, read the
// best grasp from the struct, and write the same JSON as `grasp plan`.
//   build/plan_api_example meshes/mug.obj
#include <iostream>

#include <nlohmann/json.hpp>

#include "grasp/io/plan_json.hpp"
#include "grasp/plan/plan_mesh.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_api_example MESH\n";
    return 2;
  }
  grasp::PlanRequest request;
  request.mesh_path = argv[1];
  request.plan.sampler.fingers = 3;
  request.plan.sampler.mu = 0.5;
  request.plan.sampler.seed = 7;
  request.plan.top = 3;
  try {
    const grasp::MeshPlan plan = grasp::plan_mesh(request);
    if (!plan.holds()) {
      std::cerr << "no grasp holds: " << grasp::why_none(plan) << "\n";
      return 1;
    }
    const grasp::PlannedGrasp& best = plan.result.grasps[0];
    std::cout << "mass " << plan.load.mass << " kg, best score " << best.score << ", holds up to "
              << best.assessment.capacity * plan.load.mass << " kg\n";
    for (int i = 0; i < best.n; ++i)
      std::cout << "  finger " << i << " at " << best.fingers[i].p_OC.transpose() << " m pushes "
                << best.force_to_apply(i).transpose() << " N\n";
    std::cout << grasp::plan_json(plan).dump().size() << " bytes of plan JSON\n";
  } catch (const std::invalid_argument& e) {  // grasp::InputError and grasp::FileError
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
