// The 40 roots of the generic complex geometry (generic_joints: complex joints drawn from the
// seed's complement) at the chart and start parameters of the default seed, stored:
// geometry_path_roots carries them to any other geometry along the line of geometries, which
// makes the start system of a new geometry 40 paths instead of the 128 of a total-degree
// homotopy and the monodromy loops. The table holds them as build_generic_system computes them
// (StartRoots::kComputed: that route, with complex symmetric A_i), in hexadecimal floating
// point. The assemblies tests compute them afresh and compare the sets
// (tests/assembly/stored_start_roots_test.cpp), whose disabled test PrintsTheGenericTable is
// the generator: after a change of the chart, the seed or the generic joints, run
//   build/default/tests/assembly/stored_start_roots_test --gtest_also_run_disabled_tests
//   --gtest_filter='*PrintsTheGenericTable'
// and paste its output over kGenericRootCount and kGenericRoots below.

#include <array>

#include "assembly/assembly_homotopy.hpp"

namespace tmbs::detail {
namespace {

// Root k: Re y_0, Im y_0, ..., Re y_6, Im y_6 in the chart of the default seed.
constexpr int kGenericRootCount = 40;
constexpr std::array<std::array<double, 14>, kGenericRootCount> kGenericRoots = {{
    {0x1.8c3e39375d46bp-5, 0x1.6e8154c0df28bp+0, -0x1.1a21bc0ec49fep-1, -0x1.031e0b61555acp-2,
     -0x1.5975df8d85374p-1, -0x1.8698471c2badcp-3, 0x1.b6b1dc0817529p-1, -0x1.b7caf35275d37p-3,
     -0x1.4c0bfcdaf62bfp-4, 0x1.4006ea46b03b5p-1, -0x1.93928d80cacd6p-2, -0x1.e1152a1e065d6p-5,
     -0x1.22d43b5409999p+0, -0x1.a3fc2603679bep-1},
    {0x1.efe3e9544ba7bp-3, 0x1.eb497c2d6c9c4p-1, -0x1.f4f4a10f3baebp-3, -0x1.409216c1a6f4fp-4,
     -0x1.51976652e1addp-2, 0x1.5e9ea9a0cd036p-4, 0x1.8a4eabf0d9ebfp-1, -0x1.d81bf3c951e02p-5,
     -0x1.216705e27fba8p-3, 0x1.9a5d388e103edp-2, -0x1.226512664d5ddp-1, 0x1.5ee392e747f4p-5,
     -0x1.07cab11eed4f7p+0, -0x1.305541b0ef674p-1},
    {0x1.0a20478ef53d7p+0, -0x1.2a70a2b0d2413p-3, 0x1.e017e0ce2ce47p-3, -0x1.32df23ab88c98p-3,
     -0x1.6d312801c89c5p-2, 0x1.c79befcb9c747p-3, 0x1.15e211b591e81p-2, 0x1.02930c6941432p-1,
     -0x1.bd35f1487501p-2, 0x1.02d8ccfb25056p-4, -0x1.0c3b66fa0ceddp+0, 0x1.5a636a75e807p-3,
     -0x1.9b524509bade7p-2, -0x1.f889cbfe839aap-2},
    {-0x1.d38a5b073b1cp-5, 0x1.2a3a7881eea21p-1, -0x1.197753cff5078p-2, -0x1.a5fc6a8834a1bp-4,
     -0x1.09d1a5e6199dep-1, 0x1.23ff777d9d946p-5, 0x1.faf69ff85ae08p-1, 0x1.b11d64568d19fp-2,
     -0x1.6be48ef7bd539p-1, 0x1.20165289165dep-2, -0x1.37c976f6fb65p-1, 0x1.0cbdb7bef3c8cp-2,
     -0x1.525ce58765a27p+0, -0x1.e60fd1198585dp-1},
    {-0x1.936df63890101p-3, 0x1.4a727e24e9b92p+0, -0x1.f1adeed555eabp-2, -0x1.43ecbb89c1df3p-2,
     -0x1.1662eb7f52135p-1, -0x1.1c1faa5ae0e6cp-2, 0x1.428b6cb9f0b1ep+0, 0x1.1fdaf6bbb8086p-6,
     -0x1.b7227121c6f0cp-3, 0x1.082fca0631443p+0, -0x1.07692f46a469ep-1, 0x1.98a8e47d93c03p-5,
     -0x1.355599f041befp+0, -0x1.03acd43bd2111p+0},
    {0x1.2693b73af6e7bp+0, 0x1.c6c80acc81522p+0, -0x1.4ca52f7808776p-3, 0x1.158819970c93fp-5,
     0x1.8fcfcaf3470a9p-4, 0x1.b46b2c37e58bfp-2, 0x1.07213d0e38211p-1, -0x1.cdb8b5c24e9dcp-1,
     0x1.8803d4a1e433ap-1, 0x1.f5d03acabf2p-4, -0x1.44bf4888429a6p-1, 0x1.f12881d9c8673p-4,
     -0x1.9b109649b723p+0, 0x1.12991ab95a53p-1},
    {0x1.7d369f6f454c1p-6, 0x1.20dbdd21c6802p+0, -0x1.08f93b35cd24p+0, -0x1.646e8059821eap-2,
     -0x1.68d71ff88dce8p+0, -0x1.6e62241d62d44p-2, 0x1.e07aab2c7ec3bp+0, -0x1.fa12ff4555de3p-4,
     -0x1.0b3d3a3d81578p-2, 0x1.b5476ff311d3fp-1, -0x1.64e2ff1669e82p-1, 0x1.a1bd7fb8ac3f6p-2,
     -0x1.1096313c0c8a9p+0, -0x1.020a70b7c68c9p-1},
    {-0x1.61918250a3478p-3, 0x1.dce8ffd279518p-1, -0x1.bdbc62b49b3b2p-2, -0x1.25f7ead5b590ep-2,
     -0x1.f30e63054f785p-1, -0x1.5c1b60534d905p-4, 0x1.6627777b4ea7cp+0, 0x1.922ae9bd118d2p-3,
     -0x1.a08cfd3311672p-2, 0x1.0fe50b8451439p+0, -0x1.aa79b275cc6cfp-1, 0x1.f3b5bdca3f657p-3,
     -0x1.28a2952534e39p+0, -0x1.a078594ecd0ccp-1},
    {0x1.b730caa9a5e06p-6, 0x1.cf094bd678fe8p-1, -0x1.8d369d5ae03c6p-3, -0x1.91ea7ec9c7814p-5,
     -0x1.7e3b665863e58p-1, 0x1.2707872ad650fp-1, 0x1.41afcc64f1524p+0, -0x1.4b464048fa138p-3,
     0x1.fd569090ca077p-6, 0x1.008e416005ba4p+0, -0x1.75c00a005b774p-1, 0x1.612e8757afb41p-2,
     -0x1.3851da0311ef7p+0, -0x1.0dd18c1b300b5p-1},
    {-0x1.1e60320042515p-3, 0x1.8b3ac8bebcd3p+0, -0x1.3612f4984ad12p-1, -0x1.7f264aebc77c7p-2,
     -0x1.00bda95fa979dp-1, -0x1.9c3162ada6092p-2, 0x1.37ba9c44cca6ap+0, -0x1.937fd08751643p-4,
     -0x1.47e6a1310c86fp-3, 0x1.dd5a165e8cbc6p-1, -0x1.98e1493359f0cp-2, -0x1.bb28b568a6f4ap-6,
     -0x1.344757f6ecefep+0, -0x1.20f1144725f85p+0},
    {0x1.5a5d94dfaf362p-1, 0x1.877e92b837d76p-1, -0x1.a043c08c33b54p-1, 0x1.e34dd180ab023p-13,
     -0x1.4164b7076b847p-1, -0x1.e23e1ef695e3p-3, 0x1.b6ef3f62127a3p-1, -0x1.db529c80e625fp-5,
     -0x1.3f3944cb6eca2p-4, 0x1.eb56bf0e0ddacp-3, -0x1.1c5711188283bp-1, -0x1.4003c58811c22p-5,
     -0x1.12773377b6b85p+0, -0x1.bbd0fa48a233p-2},
    {-0x1.1c5725950dfacp-4, 0x1.61ba62e38750bp-2, -0x1.4edb248547aa4p-4, -0x1.c5954b2c4c188p-2,
     0x1.2909f06a9b832p-3, -0x1.d21a9a096ee5ep-1, 0x1.3064b059950eep+0, 0x1.0a6030fe8ac12p-1,
     -0x1.66b12ed47f251p-3, 0x1.4a65558988a33p-2, -0x1.4d5c557be4d3bp-1, 0x1.0389feb605be2p-2,
     -0x1.2f89acbe3de07p+0, -0x1.839600d049e72p-1},
    {0x1.2fc647ad7a9e1p-3, 0x1.60f2dffa599abp+1, -0x1.5eead98541838p-1, 0x1.9f8cfc8d23999p-5,
     -0x1.e4e0fec556fp-1, -0x1.e15cbde98a922p-2, 0x1.c864bffb4ace7p+0, -0x1.1d2880fe5c8f9p-2,
     0x1.2e59758f9df54p-1, 0x1.fab1241241beep-1, -0x1.62d970a621af7p-1, -0x1.07c6667cd3cb4p-1,
     -0x1.1ccfbee36b4f8p+1, -0x1.3d8085324d38dp+0},
    {-0x1.462bbfbdb5658p-3, 0x1.548273764748ep+0, -0x1.c78d3098859cbp-2, -0x1.c2d4cd1bcad4ap-1,
     -0x1.4ae8a1d5f8eap-1, -0x1.b9398bf12b46fp-1, 0x1.dd587fd12f2d8p+0, 0x1.4b7a0b894d4cp-1,
     -0x1.3dfd11141de5bp-2, 0x1.ff771dc5340f1p-1, -0x1.de7d744f4a04p-1, 0x1.9da686d019269p-2,
     -0x1.162abc200f80cp+0, -0x1.033b29a65a852p+0},
    {-0x1.7d669d0251256p-4, 0x1.a74e196d25591p-2, -0x1.d154f5388501bp-4, -0x1.002a8b3e57709p-1,
     -0x1.24b0e343431dfp-2, -0x1.4db6a306c2b3cp-1, 0x1.d9386668b58ddp-1, 0x1.4ecf560ed0995p-1,
     -0x1.3baeb5875731fp-1, 0x1.ade685cc2ad27p-4, -0x1.502ba3b627074p-1, 0x1.e4398851f38e2p-3,
     -0x1.1bf11a19bd8cfp+0, -0x1.150f4b789da16p+0},
    {0x1.043bf3f71060dp+0, 0x1.79ce924910169p+0, -0x1.1be359a1c0d5bp-1, 0x1.125bba008dc8fp+0,
     -0x1.71f3e37ff681cp-1, 0x1.d5ac8ebbb5c6cp+0, 0x1.9fcd58d3b3967p-1, -0x1.ca35dc6f34debp-1,
     0x1.33b08e8f73157p-3, 0x1.641535aa24d02p-2, -0x1.9aacfede32b61p-2, 0x1.8134e5a1401a1p-1,
     -0x1.12b2732cdbfd3p+1, -0x1.5777d1b6c03efp-1},
    {-0x1.e796cfbd3d9adp-4, 0x1.ef531e29b4329p-5, 0x1.2ed78f98271c6p+0, 0x1.d39e2a2d627c8p-3,
     0x1.2e26b86842071p+0, 0x1.28559ba79bd04p-3, -0x1.dc02064112ce2p+0, 0x1.03fab839851dep+0,
     -0x1.223a13b20f7dcp+0, -0x1.1189d909b85bap-1, -0x1.41fe0fea082f6p-2, -0x1.2af489cce6749p+0,
     0x1.7f71bdf2d0b3dp-2, -0x1.b46d7617b4754p-1},
    {0x1.3b10e3e56b5e4p+0, 0x1.fb033b675d0c4p-2, -0x1.c035211220602p-2, 0x1.e2c0c6bbb664bp-4,
     -0x1.9c6c328436f94p-1, 0x1.b5893a1812263p-4, -0x1.ea12a39f452aep-5, -0x1.4fb9e2b138d3ep-2,
     -0x1.ceedda9bcf89p-3, -0x1.03fd55f510283p-1, -0x1.c055a6431721ap-5, -0x1.9dec660d60983p-6,
     -0x1.40b393e48a1cap-1, 0x1.c77d0b17327a5p-1},
    {-0x1.7bb95c2fd64d5p-2, 0x1.732ca8c156eb5p+0, -0x1.6ec77dc58f6aep-2, -0x1.3b15160d08bfbp-1,
     -0x1.98316246013dp-2, -0x1.06f96a4cf9152p-2, 0x1.48c20ff2755b6p+0, -0x1.71d9f18960077p-5,
     -0x1.f898891ead416p-3, 0x1.ce2d5bfdc34c9p-1, -0x1.4b79e74048bdap-2, 0x1.2d19aadd9845ap-3,
     -0x1.d842b4cb0641cp-1, -0x1.fd281b5e39ce3p-1},
    {0x1.0b8a5c53347eap-5, 0x1.243ec8512ec7ep+0, -0x1.e93cab8ec9b1p-1, 0x1.0c887cccd27efp-3,
     -0x1.fecd6f3235f82p-1, 0x1.a8085e3767d77p-4, 0x1.d98aee930c2dp+0, 0x1.a393cacdf735p-3,
     -0x1.9222aa56036d5p-3, 0x1.d8555b6dfbd7cp-1, -0x1.2876e3f078669p+0, 0x1.50c9965cc7fe9p-2,
     -0x1.785427e4f3dd2p+0, -0x1.2e704a35d8b35p+0},
    {-0x1.e0a379c3188d9p+0, 0x1.d07499f75adfcp+0, -0x1.763ae64d773e1p-2, -0x1.dc7f983d94b8ap-1,
     0x1.a2d6bca1e35dfp-1, -0x1.1c9a52b10089bp-1, 0x1.110a77f5f70dbp+1, 0x1.25da623f34737p-3,
     -0x1.0bc5f1f5a0249p-1, 0x1.36ac5d8e8f75cp+1, -0x1.a9107a98daaf4p-2, -0x1.d612df97d3363p-2,
     -0x1.414f055646fbcp+0, -0x1.254796eb9704dp+1},
    {0x1.e066280dc1f96p-3, 0x1.84888439d2a8dp-1, -0x1.80f606d5df6c4p-4, 0x1.70e13e1545a96p-4,
     0x1.eaac43541b426p-5, 0x1.94efa5da673a2p-2, 0x1.717cdbdcda89cp-1, 0x1.b49f806a97331p-4,
     -0x1.cc7ac4c06d33p-2, 0x1.c1aaa0464d1ccp-2, -0x1.27f0b526643bdp-2, 0x1.90096e9005555p-4,
     -0x1.47970eb89b5afp+0, -0x1.71bdfaa1ecf75p-1},
    {-0x1.19392811e7113p-1, 0x1.017c0b601646cp+1, -0x1.eeee6ed17d17cp-2, -0x1.4a73fed90ce02p-1,
     0x1.204988b4f3a8fp-2, -0x1.79978452b75bfp-1, 0x1.4312d28ec0ca7p+1, -0x1.1b5b988390968p-7,
     0x1.1228953683afdp+0, 0x1.c21b1b5c2d4c9p-1, -0x1.654e97dc8b311p-2, 0x1.f33c4880a289p-3,
     -0x1.44fe70df78eb4p+1, -0x1.a2499fd4ced5ap+0},
    {-0x1.1592794c47085p-3, 0x1.2eec17e0d7273p+0, -0x1.739b0889a9723p-1, -0x1.b54b87419e513p-3,
     -0x1.94534c84c73b5p+0, -0x1.7669e9f85b02bp-2, 0x1.cc34727a81943p+0, 0x1.611716f474c12p-2,
     -0x1.380622190ad58p-1, 0x1.4aa735aee4045p+0, -0x1.2beb2ef045f9ep+0, 0x1.dd8cf2da492e5p-3,
     -0x1.8b119e5e90766p+0, -0x1.b3b56e6d85a0bp-1},
    {-0x1.7177c866807afp-2, 0x1.34f1e6170a422p-1, -0x1.c2566589777a1p-2, -0x1.49d342a951617p-3,
     -0x1.2d811098c8531p+0, 0x1.ce6cfd30c7323p-1, -0x1.64bf9215f7405p-4, 0x1.b72d3f8dded71p-2,
     -0x1.4635e8064531cp+0, 0x1.40a221e9ad3a3p-1, 0x1.2a3ab9b5960efp-5, -0x1.33978c26a9cf5p-3,
     0x1.2e28d09415aaap-1, -0x1.4eeb117bfeb86p-2},
    {-0x1.20c8c8d68250bp-1, 0x1.8d19cfb678676p-1, -0x1.d18c291707dcep-2, -0x1.24f8716e915d3p-1,
     -0x1.8524ef96d4ca1p+0, 0x1.a7f06d008ba18p-2, 0x1.5d61b0373e4dcp+1, -0x1.e1d1b60ef1edfp-2,
     -0x1.06f38345f673ep-1, 0x1.812628b4367abp-1, -0x1.918dc00afd009p-1, 0x1.f37a49d5712abp-1,
     -0x1.5472e9008fb34p+0, -0x1.5312d1b55befap+0},
    {0x1.77b4486fcec62p-1, 0x1.33c32ffb5d6aep+0, 0x1.143b6ea59f1efp-6, 0x1.928b0e54afcb3p-2,
     -0x1.c1f5e1b98e71ep-1, 0x1.c799e52dfbc1ap-1, 0x1.2a7b275238aa7p+0, -0x1.956b6d20ecd17p-2,
     0x1.deeeb0ddbe2bap-2, 0x1.424f1e188a69bp+0, -0x1.2dcdd81d93524p+0, 0x1.6339f794af306p-2,
     -0x1.97a4eb9968735p+0, 0x1.bebdca3825cbp-2},
    {0x1.116e8111a5567p-1, 0x1.0ea831b041b89p-1, -0x1.547c4962a1fa7p-1, 0x1.0f18455625ca2p-3,
     -0x1.7ec0fa47f0318p+0, 0x1.220c832b8e426p-1, 0x1.8b81408cbb39ep-2, -0x1.70634d57a146dp-1,
     -0x1.261a76ca3d479p-1, 0x1.4ba90cfbe37d3p-5, -0x1.09da357513dfbp-5, 0x1.c1f67c2cfed85p-3,
     -0x1.7cdadce5381e2p-4, 0x1.22c2ff043d595p-1},
    {-0x1.ecd16f47fcf0ap-3, 0x1.5db469bdb5af4p+0, -0x1.4c097ba567d3ep-1, -0x1.e82d4d27d2997p-2,
     -0x1.0e0329dffa356p-2, -0x1.76659fc59c0dfp-2, 0x1.36540acd22a5fp+0, 0x1.4e980db1ed12ap-3,
     -0x1.42d4af428ebefp-2, 0x1.7fab4e1886decp-1, -0x1.0afb871be0cc7p-1, -0x1.7fc2c22dd40a4p-10,
     -0x1.06d9e5ce42fd8p+0, -0x1.4a7e01d5a8138p+0},
    {-0x1.6a153f4ffc74fp+0, 0x1.76dd9ab8851a6p+0, -0x1.5b559e1f420e4p-1, -0x1.fc90649555adbp-1,
     -0x1.79fd53b9898a7p+0, -0x1.686c7b9924d6fp-1, 0x1.ea445c90e0cc4p+1, 0x1.4004191c723b7p-6,
     -0x1.30213f600b892p-3, 0x1.96212e1f027a3p+0, -0x1.a882820c4bf1dp-1, 0x1.2d3611a9bc972p+0,
     -0x1.b859a78111fc4p-1, -0x1.95e47720030c8p+1},
    {-0x1.d51b21667c93cp-1, 0x1.7cd1f8cc40027p+0, -0x1.adbb0ba13d685p-2, -0x1.03fc2806e36bbp-1,
     0x1.34a4c97103246p-2, -0x1.64be0ed3730b6p-2, 0x1.6c16088476a76p+0, 0x1.b31f750ad4553p-2,
     -0x1.04548aa95d167p-1, 0x1.7b3d114126ffp+0, -0x1.88caf1ac541cfp-2, -0x1.36e9745e12539p-3,
     -0x1.3705bfafdf1abp+0, -0x1.88255db727a97p+0},
    {-0x1.2bd1f1c889fbfp-2, 0x1.00ebf0581fff3p+0, -0x1.90e9073149046p-2, -0x1.552aebe8fc0c6p-2,
     -0x1.3180e8b8ba7b8p-1, -0x1.8e6cea793deefp-6, 0x1.4627535f6c003p+0, 0x1.56b208b3984bp-4,
     -0x1.5b4dd33dfd021p-2, 0x1.09773a1a4bf8dp+0, -0x1.337996c32e8fcp-1, 0x1.c1f1423cc0563p-3,
     -0x1.12b2dc51e89dbp+0, -0x1.c9c55b0b0a863p-1},
    {0x1.249166de75d4fp-3, 0x1.2f4b424d2d532p-1, -0x1.5793e320eb464p-7, -0x1.4d4de2cb3b9f7p-1,
     -0x1.7eb4bc1b69c6p-1, -0x1.176910d6e4ecbp+0, 0x1.5b74e123dc032p+0, 0x1.84632a6297365p+0,
     0x1.ba57d94b265fp-4, 0x1.46cf6c0dc8797p-1, -0x1.5e421394a8139p+0, 0x1.aadd8d51d4333p-2,
     -0x1.c1ad9fabc19dp-2, -0x1.6b5c3f018c7a8p-1},
    {-0x1.419fef4043662p+1, 0x1.1904946d856e9p+0, 0x1.acc4382f3c249p-7, -0x1.c82ac32471215p+0,
     0x1.6545a7eda346ap+1, -0x1.bfeb402232aedp+0, 0x1.68cee4b10be4ep+0, 0x1.82c296cb5c09ap+1,
     -0x1.af73d1be58dc4p-1, 0x1.7f6de6f93ea3ep+0, -0x1.a5b984a8880fcp-1, -0x1.e247ec6fe742cp-1,
     -0x1.7a7cbea18393dp+0, -0x1.fe0610656a9bbp+1},
    {0x1.f9ab26847d808p-2, 0x1.0bf7b6638aecap+0, -0x1.c10939722a70bp-1, 0x1.805b6b47a2a6p-2,
     -0x1.5e0c44832a4ap-1, 0x1.6b1487fd2254fp-2, 0x1.3687df7ecb5a2p+0, 0x1.5372a53e22e3fp-6,
     0x1.1570300832c63p-4, 0x1.2587aa8b72d2bp-1, -0x1.0eda2d27a220bp+0, 0x1.1f5074caefc23p-4,
     -0x1.42348d4a8cf5p+0, -0x1.34a4007ef173p+0},
    {-0x1.2a49bc1e72c27p+0, 0x1.462844d1cef48p+0, -0x1.116e7f6cea5f1p+0, -0x1.44420a3775067p+0,
     -0x1.13a8df5966a6dp+1, -0x1.a19288cfa9cbcp+0, 0x1.d7bf132ad9168p+0, 0x1.513b4ca3df50ap-1,
     -0x1.7a9248fb3dadfp-1, 0x1.81fb5555aae9cp-1, -0x1.d2928531d431dp-1, 0x1.68fbe965883bp-3,
     -0x1.0751d4a0bf67bp+0, -0x1.5f83113001767p+0},
    {0x1.f760247d2a84p-1, 0x1.92e8169b33abep-1, -0x1.74235f30c30ccp-1, -0x1.abb4bcf452dc1p-3,
     -0x1.b2d5ff0694f57p+0, -0x1.47b590473d71bp+0, 0x1.6189b4588fe0dp+0, 0x1.5e3916ced2abep-1,
     -0x1.003f5f87346f3p-1, 0x1.7f4b91a837e96p-1, -0x1.12cc8e21ec3e2p+0, 0x1.fb43997ff6443p-6,
     -0x1.159486cda926fp+0, -0x1.32a8e689923aap+0},
    {-0x1.3cc210caa0153p-1, 0x1.7ecdffbf6d328p-2, 0x1.3a01ea30aa346p-2, -0x1.6ed9c5ac9e19cp-3,
     -0x1.1aac8e366b7efp-2, -0x1.662e5a7f92181p-7, 0x1.3599cbf519b2ap+0, 0x1.45f49f01d6cc2p+0,
     -0x1.02595a6f0c2ecp+0, 0x1.7e72ba82d341ap-1, -0x1.5557dd7801592p+0, 0x1.0be66f362341bp-7,
     -0x1.f155aaa72063cp-1, -0x1.6271da5c1903p-1},
    {0x1.eb403820c5757p-2, 0x1.d683d8d4a27d3p-1, -0x1.fc700925033b5p-2, 0x1.9b8bcaf408549p-4,
     -0x1.ac4678e192e1p-1, 0x1.158d0269071bep-3, 0x1.f88b31c5dc9cp-3, -0x1.d972ea51ae915p-1,
     -0x1.6750a0c775839p-4, -0x1.82ab8795d32bep-5, -0x1.334653b5c49a1p-8, 0x1.1a7c6627d6de9p-3,
     -0x1.aed7a364979f1p-1, 0x1.8184b14ac614fp-3},
    {-0x1.e0c6236d6d62dp-2, 0x1.15bd3ff7d99aap+0, -0x1.f1d93bfe14a44p-2, -0x1.847f8d8e28668p-2,
     -0x1.e99b4bfd56bc2p-2, -0x1.d0950a1ce4512p-3, 0x1.a6b9bdcf52781p+0, 0x1.5c83c3b5b08p-2,
     -0x1.0a0fb3f886bebp-1, 0x1.b9ebab5e29396p-1, -0x1.8fddc36f7264bp-1, 0x1.4c444547f421fp-2,
     -0x1.3685e2f429c9bp+0, -0x1.2236b9a2990d8p+0},
}};

}  // namespace

bool stored_generic_roots(StartSystem& system, std::uint64_t seed) {
  if (seed != kAssemblySeed) {
    return false;
  }
  std::array<Vector7c, kMaxAssemblyModes> roots;
  for (int k = 0; k < kGenericRootCount; ++k) {
    const auto& row = kGenericRoots[static_cast<std::size_t>(k)];
    Vector7c& y = roots[static_cast<std::size_t>(k)];
    for (int c = 0; c < 7; ++c) {
      y(c) =
          Complex(row[static_cast<std::size_t>(2 * c)], row[static_cast<std::size_t>(2 * c + 1)]);
    }
    if (!regular_point(system, y)) {
      return false;
    }
  }
  system.roots = roots;
  system.count = kGenericRootCount;
  return true;
}

}  // namespace tmbs::detail
