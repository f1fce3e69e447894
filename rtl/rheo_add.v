`default_nettype none
// N register stores of a sum (SUB = 0) or difference (SUB = 1) of two W-bit
// words (C++: the fixed engine's add / sub of two registers): each exact in
// W+1 bits, stored back into W bits by rheo_quantize with no fraction bits to
// drop, so only OVF acts (wrap or saturate). Components packed, c at
// [W*c +: W]. Combinational: the caller registers the output.
module rheo_add #(
  parameter integer W   = 16,
  parameter integer N   = 3,  // components
  parameter integer SUB = 0,  // 0: a + b, 1: a - b
  parameter integer SW  = 5,
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire [N*W-1:0] i_a,
  input  wire [N*W-1:0] i_b,
  output wire [N*W-1:0] o_word,
  output wire [N-1:0]   o_ovf
);
  genvar c;
  generate
    for (c = 0; c < N; c = c + 1) begin : g_c
      wire [W:0] a = {i_a[W*c+W-1], i_a[W*c +: W]};
      wire [W:0] b = {i_b[W*c+W-1], i_b[W*c +: W]};
      rheo_quantize #(.IW(W+1), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_q (
        .i_value(SUB != 0 ? a - b : a + b), .i_shift({SW{1'b0}}), .o_word(o_word[W*c +: W]), .o_ovf(o_ovf[c]));
    end
  endgenerate
endmodule
`default_nettype wire
