`default_nettype none
// Pipelined divider of stage (3): linv = 1 / len (docs/fixed-point.md 2.2;
// C++: ReciprocalOperator::applyIterative). Dividend 2^(FI+FO), restoring
// division with one quotient bit per stage (FI+FO+1 stages), rounded by RND
// (half-up: +1 when 2 rem >= D; half-even: +1 when 2 rem > D, or = D and q
// odd) and fitted into OW bits. A divisor <= 0 gives the largest word and
// o_ovf. Latency FI+FO+3 clocks, one new operand every clock.
module rheo_recip #(
  parameter integer IW  = 16,  // divisor word (signed)
  parameter integer FI  = 8,   // its fraction bits
  parameter integer FO  = 8,   // fraction bits of the quotient register
  parameter integer OW  = 16,
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire          i_clk,
  input  wire [IW-1:0] i_value,
  output wire [OW-1:0] o_quot,
  output wire          o_ovf
);
  localparam integer NQ   = FI + FO + 1;  // quotient bits
  localparam integer REMW = IW + 1;       // rem < D < 2^(IW-1), shifted once

  reg [IW-1:0]   d_r    [0:NQ];
  reg [NQ-1:0]   q_r    [0:NQ];
  reg [REMW-1:0] rem_r  [0:NQ];
  reg            zero_r [0:NQ];

  always @(posedge i_clk) begin
    d_r[0]    <= i_value;
    zero_r[0] <= i_value[IW-1] || (i_value == {IW{1'b0}});
    q_r[0]    <= {NQ{1'b0}};
    rem_r[0]  <= {REMW{1'b0}};
  end

  genvar s;
  generate
    for (s = 0; s < NQ; s = s + 1) begin : g_iter
      // bit NQ-1-s of the dividend 2^(NQ-1): one only in the first stage
      wire            nbit = (s == 0);
      wire [REMW-1:0] rem2 = {rem_r[s][REMW-2:0], nbit};
      wire [REMW-1:0] dext = {1'b0, d_r[s]};
      wire            take = (rem2 >= dext);
      always @(posedge i_clk) begin
        d_r[s+1]    <= d_r[s];
        zero_r[s+1] <= zero_r[s];
        q_r[s+1]    <= {q_r[s][NQ-2:0], take};
        rem_r[s+1]  <= take ? (rem2 - dext) : rem2;
      end
    end
  endgenerate

  wire [REMW:0] twice = {rem_r[NQ], 1'b0};
  wire [REMW:0] dwide = {2'b00, d_r[NQ]};
  wire inc = (RND == 1) ? (twice >= dwide)
           : (RND == 2) ? ((twice > dwide) || ((twice == dwide) && q_r[NQ][0]))
           : 1'b0;
  wire [NQ+1:0] rounded = {2'b00, q_r[NQ]} + {{(NQ+1){1'b0}}, inc};
  wire [OW-1:0] fitted;
  wire          fit_ovf;
  rheo_quantize #(.IW(NQ+2), .OW(OW), .SW(1), .RND(RND), .OVF(OVF)) u_fit (
    .i_value(rounded), .i_shift(1'b0), .o_word(fitted), .o_ovf(fit_ovf));

  reg [OW-1:0] quot_out_r;
  reg          ovf_out_r;
  always @(posedge i_clk) begin
    quot_out_r <= zero_r[NQ] ? {1'b0, {(OW-1){1'b1}}} : fitted;
    ovf_out_r  <= zero_r[NQ] | fit_ovf;
  end
  assign o_quot = quot_out_r;
  assign o_ovf  = ovf_out_r;
endmodule
`default_nettype wire
