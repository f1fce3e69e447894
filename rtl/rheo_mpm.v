`default_nettype none
// Mass-point module (Fig. 6; C++: FixedEngineImpl::mpmBlock): one mass per
// clock. f_sum = (f_R + f_S) + F_ext, dv/dt = m_inv f_sum, the two Euler
// modules (v += h dv/dt; x += h v, with the new v when i_symplectic), a
// fixed vertex keeps x and gets v = 0. Constant multipliers with the static
// decimal point (rheo_cmul). Latency 6 + OUT_PAD clocks (OUT_PAD registers
// after the write-back stage pad it to a given latency). Vectors packed {z, y, x}.
module rheo_mpm #(
  parameter integer TW  = 10,  // tag: the vertex address
  parameter integer OUT_PAD = 0,
  parameter integer W   = 16,
  parameter integer CW  = 16,
  parameter integer SW  = 5,
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire          i_clk,
  // one mass: state, external force, the two force accumulators
  input  wire          i_valid,
  input  wire [TW-1:0] i_tag,
  input  wire          i_fixed,
  input  wire [3*W-1:0] i_x, i_v, i_fext, i_fr, i_fs,
  // constants 1/m and h with their decimal points; integrator
  input  wire [CW-1:0] i_cminv, i_ch,
  input  wire [SW-1:0] i_wminv, i_wh,
  input  wire          i_symplectic,
  // new state, to be written back at o_tag
  output wire          o_valid,
  output wire [TW-1:0] o_tag,
  output wire [3*W-1:0] o_x, o_v
);
  localparam [SW-1:0] S0 = {SW{1'b0}};
  localparam integer BW = 2 + TW + 6*W;  // valid, fixed, tag, x, v

  // ---- f_sum
  wire [3*W-1:0] fsum_d;
  genvar c;
  generate
    for (c = 0; c < 3; c = c + 1) begin : g_fsum
      wire [W+1:0] s = {{2{i_fr[W*c+W-1]}}, i_fr[W*c +: W]} + {{2{i_fs[W*c+W-1]}}, i_fs[W*c +: W]}
                     + {{2{i_fext[W*c+W-1]}}, i_fext[W*c +: W]};
      wire ovf;
      rheo_quantize #(.IW(W+2), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_q (
        .i_value(s), .i_shift(S0), .o_word(fsum_d[W*c +: W]), .o_ovf(ovf));
    end
  endgenerate
  reg [3*W-1:0] fsum1_r;
  always @(posedge i_clk) fsum1_r <= fsum_d;
  wire [BW-1:0] band1;
  rheo_delay #(.WIDTH(BW), .DEPTH(1)) u_b1 (.i_clk(i_clk), .i_d({i_valid, i_fixed, i_tag, i_x, i_v}), .o_q(band1));

  // ---- dv/dt = m_inv f_sum; dv = h dv/dt
  wire [3*W-1:0] acc_d, dv_d;
  reg  [3*W-1:0] acc2_r, dv3_r;
  generate
    for (c = 0; c < 3; c = c + 1) begin : g_acc
      wire ovf_a, ovf_d;
      rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_acc (
        .i_x(fsum1_r[W*c +: W]), .i_c(i_cminv), .i_w(i_wminv), .o_word(acc_d[W*c +: W]), .o_ovf(ovf_a));
      rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_dv (
        .i_x(acc2_r[W*c +: W]), .i_c(i_ch), .i_w(i_wh), .o_word(dv_d[W*c +: W]), .o_ovf(ovf_d));
    end
  endgenerate
  always @(posedge i_clk) begin
    acc2_r <= acc_d;
    dv3_r  <= dv_d;
  end
  wire [BW-1:0] band3;
  rheo_delay #(.WIDTH(BW), .DEPTH(2)) u_b3 (.i_clk(i_clk), .i_d(band1), .o_q(band3));
  wire [3*W-1:0] v3 = band3[0 +: 3*W];

  // ---- v' = v + dv
  wire [3*W-1:0] vn_d;
  wire [2:0]     vn_ovf;
  rheo_add #(.W(W), .N(3), .SW(SW), .RND(RND), .OVF(OVF)) u_vn (
    .i_a(v3), .i_b(dv3_r), .o_word(vn_d), .o_ovf(vn_ovf));
  reg [3*W-1:0] vn4_r;
  always @(posedge i_clk) vn4_r <= vn_d;
  wire [BW-1:0] band4;
  rheo_delay #(.WIDTH(BW), .DEPTH(1)) u_b4 (.i_clk(i_clk), .i_d(band3), .o_q(band4));
  wire [3*W-1:0] x4 = band4[3*W +: 3*W];
  wire [3*W-1:0] v4 = band4[0 +: 3*W];

  // ---- dx = h v (old v: explicit Euler; new v: symplectic)
  wire [3*W-1:0] dx_d;
  generate
    for (c = 0; c < 3; c = c + 1) begin : g_dx
      wire ovf;
      rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_dx (
        .i_x(i_symplectic ? vn4_r[W*c +: W] : v4[W*c +: W]), .i_c(i_ch), .i_w(i_wh),
        .o_word(dx_d[W*c +: W]), .o_ovf(ovf));
    end
  endgenerate
  reg [3*W-1:0] dx5_r, vn5_r, x5_r;
  reg           fixed5_r, v5_r;
  reg [TW-1:0]  tag5_r;
  always @(posedge i_clk) begin
    dx5_r <= dx_d; vn5_r <= vn4_r; x5_r <= x4;
    fixed5_r <= band4[BW-2]; v5_r <= band4[BW-1]; tag5_r <= band4[BW-3 -: TW];
  end

  // ---- x' = x + dx; a fixed vertex keeps x, v = 0
  wire [3*W-1:0] xn_d;
  wire [2:0]     xn_ovf;
  rheo_add #(.W(W), .N(3), .SW(SW), .RND(RND), .OVF(OVF)) u_xn (
    .i_a(x5_r), .i_b(dx5_r), .o_word(xn_d), .o_ovf(xn_ovf));
  reg [3*W-1:0] x6_r, v6_r;
  reg           v6valid_r;
  reg [TW-1:0]  tag6_r;
  always @(posedge i_clk) begin
    x6_r <= fixed5_r ? x5_r : xn_d;
    v6_r <= fixed5_r ? {3*W{1'b0}} : vn5_r;
    v6valid_r <= v5_r;
    tag6_r <= tag5_r;
  end
  rheo_delay #(.WIDTH(1 + TW + 6*W), .DEPTH(OUT_PAD)) u_out_pad (
    .i_clk(i_clk), .i_d({v6valid_r, tag6_r, x6_r, v6_r}), .o_q({o_valid, o_tag, o_x, o_v}));
endmodule
`default_nettype wire
