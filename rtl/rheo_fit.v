`default_nettype none
// Output stage of the digit-recurrence units (rheo_sqrt, rheo_recip): the
// NB-bit unsigned result plus the rounding increment i_inc, fitted into OW
// bits by rheo_quantize (OVF: wrap or saturate) and registered. An operand
// the unit cannot take (i_bad: a negative radicand, a divisor <= 0) gives
// i_bad_word and o_ovf instead. One clock.
module rheo_fit #(
  parameter integer NB  = 16,  // result bits
  parameter integer OW  = 16,  // output word
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire          i_clk,
  input  wire [NB-1:0] i_value,
  input  wire          i_inc,
  input  wire          i_bad,
  input  wire [OW-1:0] i_bad_word,
  output wire [OW-1:0] o_word,
  output wire          o_ovf
);
  wire [NB+1:0] rounded = {2'b00, i_value} + {{(NB+1){1'b0}}, i_inc};
  wire [OW-1:0] fitted;
  wire          fit_ovf;
  rheo_quantize #(.IW(NB+2), .OW(OW), .SW(1), .RND(RND), .OVF(OVF)) u_fit (
    .i_value(rounded), .i_shift(1'b0), .o_word(fitted), .o_ovf(fit_ovf));

  reg [OW-1:0] word_r;
  reg          ovf_r;
  always @(posedge i_clk) begin
    word_r <= i_bad ? i_bad_word : fitted;
    ovf_r  <= i_bad | fit_ovf;
  end
  assign o_word = word_r;
  assign o_ovf  = ovf_r;
endmodule
`default_nettype wire
