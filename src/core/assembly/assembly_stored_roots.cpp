// The generic roots of the report's TMBS at the start parameters of the default seed, stored:
// build_start_system finds them by 128 paths of a total-degree homotopy and monodromy loops,
// 99% of the work of a one-off `tmbs assemblies`. The table holds them as the computation
// gives them, bit for bit (hexadecimal floating point); the assemblies tests compute them
// afresh, compare, and print the table to paste here when they differ.

#include <array>

#include "assembly/assembly_homotopy.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::detail {
namespace {

// Root k: Re y_0, Im y_0, ..., Re y_6, Im y_6 in the chart of the default seed.
constexpr int kStoredRootCount = 28;
constexpr std::array<std::array<double, 14>, kStoredRootCount> kStoredRoots = {{
    {-0x1.412c54d989887p-2, 0x1.5bd82b2c52a96p+0, -0x1.9547f511a5ccdp-1, -0x1.b38e59d0a5de8p-3,
     -0x1.d47f984628853p+0, 0x1.a2353f67e1321p-1, 0x1.79b385878f5f3p+0, 0x1.0644e49825329p-1,
     -0x1.26fb6ebaa450cp-1, 0x1.339909eca9e1p-2, 0x1.ae6007879d808p-7, 0x1.c0deadde0cbbbp-2,
     -0x1.2a3d1f0f58671p+0, -0x1.82801d32999eap-4},
    {-0x1.b2bb200e378ebp-2, 0x1.89e85c8ddfc6bp+0, -0x1.e7057c27ded98p-2, -0x1.114584e1736dep-1,
     -0x1.007a816c4d3bep-2, -0x1.2cf36b37a66b2p-1, 0x1.521be617dfe6bp+0, 0x1.5dc0813fd205dp-3,
     -0x1.74375c72f9776p-2, 0x1.25104175dc172p+0, -0x1.2cd2bcd36fa52p-2, 0x1.0be424d983b67p-4,
     -0x1.120408368abb4p+0, -0x1.1d298b6def142p+0},
    {-0x1.ed01a263d3e88p-4, 0x1.48e2053b108fbp+0, -0x1.eaa1a15fcf882p-2, -0x1.d9add231cfc3dp-2,
     -0x1.0bcb28f3881c6p-1, -0x1.4f7eb79fd2004p-3, 0x1.924929b658954p+0, -0x1.ca5078862768fp-3,
     0x1.06952388f9b33p-3, 0x1.e68afc9c55a68p-1, -0x1.f64c1743b2053p-2, 0x1.0d975f6a6fb21p-2,
     -0x1.284b89d755dcfp+0, -0x1.d36471b1a1232p-1},
    {-0x1.74eea8b0a3185p-2, 0x1.50ac535883e6dp+0, -0x1.0686d3e011fcdp-1, -0x1.93f4c43bf5d1p-4,
     -0x1.0851695cb5ac9p+0, 0x1.ccd8e47d529fbp-2, 0x1.418a43d2aa129p+0, -0x1.4329f20c7a39p-2,
     -0x1.293cc10844ee4p-1, 0x1.5bc7e9ebc162fp-1, -0x1.8b13932b3e27fp-3, 0x1.5e42227f39171p-2,
     -0x1.381c2e37e15cep+0, -0x1.0ef88c607b39dp-1},
    {-0x1.9d03a27140bc8p-1, 0x1.4baf6fb273fadp+0, -0x1.52391663c254cp-1, -0x1.70f008fc151a8p-1,
     -0x1.88a4147f488f6p-2, -0x1.35ad574127946p-2, 0x1.0e3f1d68e47e3p+1, 0x1.279682e0036c1p-3,
     -0x1.75576072bf17ep-2, 0x1.37dc2fdc2425ep+0, -0x1.8f9a0d3c01aa1p-1, 0x1.c4c8ee0a94dd4p-2,
     -0x1.5771d2b8d5d12p+0, -0x1.df0d0f6537f04p-1},
    {0x1.89d842cccf32cp-2, 0x1.06e47eb89d551p+0, -0x1.6bdd4bd4121e9p-2, -0x1.479de4ae9e15fp-5,
     -0x1.14d678a8c3f6ep-3, -0x1.02af579a4a5e8p-2, 0x1.a3f2aa11a185p-1, -0x1.3ca0eb2bd553bp-2,
     0x1.e6ee2dcba1fb9p-3, 0x1.5f8772fe4cc5cp-1, -0x1.acb201324a4e1p-2, 0x1.1cf06ac619574p-3,
     -0x1.70f3fe27ea51dp+0, -0x1.44c9c77ef1246p-2},
    {0x1.7afb9886e00ebp-1, 0x1.2f6e360d59f59p+0, -0x1.0d31424e047e5p-3, 0x1.99d1184d37b6ep-5,
     -0x1.00868fb21503ep-1, -0x1.4bb6f5a69deedp-1, 0x1.384547f1d2p-1, -0x1.1277b52a84c75p-4,
     -0x1.1755c0e7187bdp-6, 0x1.6bdfc847b63abp-2, -0x1.3032bc29161e3p-1, -0x1.ff11dab789ba2p-3,
     -0x1.591d68caaa475p+0, -0x1.c35b1d0d3ac2ep-3},
    {0x1.8bbf40ebcb6dap-1, 0x1.12f697c8325edp+0, -0x1.dc4d04429d702p-2, -0x1.38258c92da278p-10,
     -0x1.df290246a2c2ap-2, 0x1.655e4e414c1f5p-5, 0x1.86dfb4e52b41cp-1, -0x1.700159861483bp-1,
     0x1.9f5c0918e7c18p-2, 0x1.320a066fc975dp-1, -0x1.9804b2dcd3e9bp-3, 0x1.59e649a62bf4ap-2,
     -0x1.17f2b27e0c025p+0, -0x1.29ced3e2f48eep-2},
    {0x1.544cfe82a40a8p-2, 0x1.1faff06a7a66dp-2, -0x1.455dd9207f473p-2, 0x1.85b6a238c81f2p-7,
     -0x1.c175c567b91d1p-3, 0x1.aa0989b8c27b1p-2, 0x1.2267561196f91p-1, -0x1.9cda1500561b2p-3,
     -0x1.30b08239eb4e1p-3, 0x1.08e0f96a95a0dp-1, 0x1.36467ee304547p-5, 0x1.4f92de4b5be04p-2,
     -0x1.8df5e14c2a12bp-2, -0x1.f0e77d68ca46fp-2},
    {0x1.ba6028cdcb056p-1, 0x1.a2838fa268b43p-1, -0x1.012a8ec5d7925p-1, 0x1.023bc1d2de2c1p+0,
     -0x1.e8f892026849ep+0, 0x1.ec1c059432e72p+0, 0x1.5a6d2dc986d24p+0, -0x1.6f363cde3e708p+0,
     0x1.db8f95088c9f8p-3, 0x1.1dda1031fa07bp-2, -0x1.378f20198cfd1p-1, 0x1.a913f157954c8p-1,
     -0x1.099fd2e38bfc8p+1, 0x1.915b44ef1ea2dp-2},
    {-0x1.bffa659815ecfp-2, 0x1.092c31e93e789p+0, -0x1.cf215adf23fcdp-2, -0x1.ba4416f5f7e0dp-2,
     -0x1.90be24309ab69p-1, -0x1.53debc67096fbp-2, 0x1.68ca8ec91af63p+0, 0x1.89384975bb89cp-2,
     -0x1.3a27f70a38dcep-1, 0x1.e4c12416d9753p-1, -0x1.4662104e0484dp-1, 0x1.48d8fee4f9b9fp-2,
     -0x1.04f6df1c17463p+0, -0x1.13211218eda07p+0},
    {-0x1.36f0a1a282052p-1, 0x1.a34ef6b0a6094p-1, -0x1.754540129cf51p-2, 0x1.84502108e1c79p-5,
     -0x1.430a6676fd13fp-1, 0x1.840485ebf280dp-5, 0x1.9c4b0eb7536e9p+0, -0x1.1ec82fb5277d3p-3,
     -0x1.5175e8bd2a57ap-4, 0x1.d79497668a014p-1, -0x1.5544a036ef819p-2, 0x1.5120ca959ea04p-2,
     -0x1.f6923a390ca24p-1, -0x1.ad1cd57639a2ap-1},
    {-0x1.1267791e1588ap+1, 0x1.6229a6473a909p+0, -0x1.08f3724db70c7p+0, -0x1.247667846bddap+0,
     -0x1.002f855e235f8p+0, 0x1.6b33c3cb71c3bp-1, 0x1.9db5f70a6670fp+1, 0x1.a8a5aa784fba8p-2,
     -0x1.96d67b53ed8f1p-1, 0x1.2e8f33c2862e9p+1, -0x1.6d8c49791e2c5p-2, 0x1.27ac7a5e7b3b1p+0,
     -0x1.f89572147b96ep-1, -0x1.242bf4de45c04p+1},
    {0x1.7a51e26fe2c0ap-3, 0x1.5de651c30d352p-1, -0x1.8774450eb48afp-1, -0x1.71c5825935519p-2,
     -0x1.dd2b13002dc4cp-1, 0x1.6e7debda681e7p-8, 0x1.3f2b6b49f51c8p+0, 0x1.08fb23305fe12p-1,
     -0x1.9aebdb0acba7ap-1, 0x1.dde58d5a6e4bbp-2, -0x1.f55c6829e765p-2, 0x1.356d57625bf02p-3,
     -0x1.684904f0c75a3p-1, -0x1.be93a3a603f85p-2},
    {0x1.9c32ef68d9a93p-8, 0x1.b40a3e30623e5p+0, -0x1.c1c689686ea9fp-1, -0x1.11c070e7ffbbdp-4,
     -0x1.7183b73afe9fbp+0, 0x1.8afdfed27d91fp+0, 0x1.b1590ebc7079cp+0, 0x1.4085d28d5d34p-3,
     -0x1.7ed7b5e26b5f7p-1, 0x1.2a396176e8a0ep-2, 0x1.8f972eb4e408ep-3, 0x1.9f43fb51e2cedp-3,
     -0x1.0e879bfb6dfc8p+0, 0x1.0abf60ea63ec9p-5},
    {-0x1.3753c1966d36ep+0, 0x1.310bde30693e4p+1, -0x1.7d76da48bdc55p+0, -0x1.ed27e3e21d302p-2,
     -0x1.0a3ec381ee606p+0, 0x1.a4df4481a27a2p-5, 0x1.a8e6c0c5f363dp+1, -0x1.8d583f03cf549p-1,
     0x1.62afd982b45e5p-4, 0x1.169b82560f2eap+1, -0x1.02afcbde815dbp-1, 0x1.1ff0724004c2fp+0,
     -0x1.d6bde5d8ccf1ep+0, -0x1.3b3aa3913695p+0},
    {-0x1.dcbecbe39a671p-1, 0x1.650289b4cb2adp+1, -0x1.ce363fc8c6ba3p-2, -0x1.0729b76be8d8ep+0,
     0x1.4967a2d97ddfp+0, -0x1.f110e4a8a7f93p-2, 0x1.209d8083c18c8p+1, -0x1.df468e2aec0bfp-1,
     -0x1.2bc560c57733fp+0, 0x1.114dd405474b2p+0, -0x1.f6abd35cc2c53p-1, 0x1.777693bc032bbp-2,
     -0x1.1be67ee7774b6p+0, 0x1.98eb7e0c4c517p-4},
    {-0x1.4d12ee04529p-1, 0x1.947800429a1a5p+1, -0x1.4e6f532288ceap+0, -0x1.1c1e9dcd817ep-2,
     -0x1.c3822d096b8b4p-2, -0x1.a42c81c5d8fap-1, 0x1.09eba17c5c4ccp+1, -0x1.2a0dcc1daf766p-1,
     0x1.72ba1f5372593p-2, 0x1.a455babfcf0d9p+0, 0x1.a47743d230fdep-3, -0x1.2b4525e43d374p-3,
     -0x1.066bc780e4602p+1, -0x1.c68f56098745ap+0},
    {0x1.64d3b1d6da446p+2, -0x1.092333844ae62p+3, 0x1.af83ea51c8727p+2, 0x1.2eae6126a0c03p+2,
     0x1.55aeebb225e18p+3, 0x1.0bfd38b111024p+3, -0x1.ba1fa9fe6a1a5p+3, -0x1.166b7724b1104p+1,
     -0x1.6dd8b66f809bep+1, -0x1.f9c21645fc291p+2, 0x1.cf72f9e720291p+2, -0x1.c1cc55865a1f2p+1,
     0x1.4cc67fdd1eb77p+3, 0x1.33813d987ee96p+2},
    {-0x1.3767470a2d4afp-2, 0x1.3278ea2d3f6afp+0, -0x1.2e0defdc8c466p-1, -0x1.5d8888c5610abp-3,
     -0x1.079b8f5163b12p+0, 0x1.80754238ac444p-3, 0x1.1458581e1cf26p+0, -0x1.57c8a4d885002p-4,
     -0x1.43e7ec8088a15p-1, 0x1.a64948c28eb65p-1, -0x1.fec04560a5b4dp-3, 0x1.90fbe3a5ac8c3p-3,
     -0x1.0e08b6c6130aep+0, -0x1.279b96caff08bp-1},
    {-0x1.6621aa1af9ab1p-2, 0x1.16420547e838fp+0, -0x1.87700356758f5p-2, -0x1.45504dfa07e2cp-2,
     -0x1.71bb56906fb76p-1, -0x1.d24afd79e46c5p-3, 0x1.6d7ae94c50ff8p+0, 0x1.2434438c10dd1p-2,
     -0x1.0b7a7c8c4506fp-1, 0x1.a628818374c88p-1, -0x1.3097bae871c08p-1, 0x1.6b57107e2ce95p-2,
     -0x1.22b6c76633062p+0, -0x1.e56fcda82fbc3p-1},
    {-0x1.03e0d385753d9p-1, 0x1.8df46fb16dbb9p+0, -0x1.102e9c93ca687p-1, -0x1.31bc9f7429f8ep-1,
     -0x1.067e46fe58b12p-2, -0x1.407a890dc438ep-1, 0x1.6392b0c90a5fcp+0, 0x1.8c2eeb1835645p-3,
     -0x1.7a194c806677ap-2, 0x1.2d3e627e963bfp+0, -0x1.337216528daeap-2, 0x1.5a158471accbdp-4,
     -0x1.0ce0b7e2ca6c1p+0, -0x1.368d52afd805ep+0},
    {0x1.3ea2be483fdcap-2, 0x1.22520026f533p-1, -0x1.5b8ebfa1cc1a6p-2, -0x1.1a00db16dfbf9p-3,
     -0x1.faeb23f454049p-3, -0x1.04febfbbc9d5ap-2, 0x1.945a05ca9c85bp-1, 0x1.2d6989b9213ccp-7,
     -0x1.c98ec5d098d1dp-1, -0x1.36d2e06c998c6p-5, -0x1.4b1c7e12ae379p-1, -0x1.18ece8799ee41p-3,
     -0x1.c26c57c341dd7p-2, -0x1.8d8311de0dd92p-2},
    {-0x1.00ef3581c29bp-2, 0x1.344bb0a64f9c4p+0, -0x1.92d63934c6537p-2, -0x1.183a88e9de3dap-1,
     -0x1.2f59170971dccp-2, -0x1.ff8232256a88ep-2, 0x1.853996bee035dp+0, 0x1.c61a445b37692p-4,
     -0x1.32d5745214e62p-6, 0x1.c976425c89076p-1, -0x1.955c62a5c561bp-1, 0x1.dd38bf70643e4p-4,
     -0x1.8c2b58a342626p+0, -0x1.8e748b45ca082p-1},
    {-0x1.711cce2ce1ccap-1, 0x1.8d02a53911ddp-3, -0x1.4c2d8ab6645e7p-1, -0x1.12a3a145fb64cp-5,
     -0x1.5c5b472e68f25p+0, 0x1.9b21d70b0fd7ap-3, 0x1.9ec452475afa1p+0, 0x1.eedc33b1350efp-1,
     -0x1.34c7cfec72219p+0, 0x1.bd69250c897f3p-1, -0x1.e65e9998732f9p-2, 0x1.5656c5b278032p-2,
     -0x1.a12d7fa56cf3ap-2, -0x1.5b22e508eb4bep-1},
    {-0x1.887f14791e5e9p+0, 0x1.62b5e86c8c3aap-4, -0x1.7ed2308db87a8p-2, 0x1.aeb7f787f58c3p-6,
     0x1.796b91ada40bfp-3, 0x1.91cb153ca6cd9p-1, 0x1.79f72e63d5566p+0, 0x1.40796c03382acp-1,
     -0x1.717f9ea3b96b5p-2, 0x1.7780118260a48p+0, 0x1.cbd97dc0a611ap-2, -0x1.3ac302524fcep-5,
     -0x1.e65f6591cdf49p-2, -0x1.1ea330f2fe2ecp+1},
    {-0x1.b890c4c9a6d66p-2, 0x1.2d4f1aa71d6f6p+0, -0x1.3900431ddb0efp-1, 0x1.d6c78f5e2f809p-4,
     -0x1.6c76abdd27af6p+0, 0x1.1cf1fe5ff4821p-2, 0x1.c0e3c48bb16fcp+0, -0x1.578491cb0378ep-2,
     -0x1.cc71e22b8ccbep-3, 0x1.8d18fcee3cb9fp-1, -0x1.bc8288b2fb08fp-2, 0x1.913f767679aaap-2,
     -0x1.5e602917eb8a9p+0, -0x1.86a2e0965425p-1},
    {-0x1.77471e779b0e4p-2, 0x1.34ea8dd9ab3aap-2, -0x1.426653fea8351p-3, -0x1.1da0d11d4cd4fp-1,
     -0x1.d5abbda582b8dp-1, -0x1.c24f0dd47df22p-2, 0x1.32bedf7fc8b9fp+0, 0x1.b23e3da5151dbp-1,
     -0x1.2a9889df8b0cfp+0, 0x1.5506448bb3685p-1, -0x1.e68f7684b8433p-1, 0x1.1702afc0e32a3p-2,
     -0x1.af882455a1d4ap-2, -0x1.d6e6036d8110ap-1},
}};

}  // namespace

bool stored_start_roots(StartSystem& system, std::uint64_t seed) {
  static const Geometry report_tmbs = tmbs_geometry();
  const Geometry& geometry = system.geometry;
  if (seed != kAssemblySeed || geometry.p_BoBi_B != report_tmbs.p_BoBi_B ||
      geometry.p_PoPi_P != report_tmbs.p_PoPi_P || geometry.hgt != report_tmbs.hgt) {
    return false;
  }
  return load_stored_roots(system, kStoredRoots);
}

bool load_stored_roots(StartSystem& system, std::span<const std::array<double, 14>> table) {
  if (table.size() > static_cast<std::size_t>(kMaxAssemblyModes)) {
    return false;
  }
  std::array<Vector7c, kMaxAssemblyModes> roots;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const std::array<double, 14>& row = table[k];
    Vector7c& y = roots[k];
    for (int c = 0; c < 7; ++c) {
      y(c) =
          Complex(row[static_cast<std::size_t>(2 * c)], row[static_cast<std::size_t>(2 * c + 1)]);
    }
    if (!regular_point(system, y)) {
      return false;
    }
  }
  system.roots = roots;
  system.count = static_cast<int>(table.size());
  return true;
}

}  // namespace tmbs::detail
