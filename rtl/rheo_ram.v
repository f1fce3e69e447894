`default_nettype none
// Block-RAM-shaped memory (Sec. 3.5): two ports with registered reads
// (read-before-write), port A reads and writes, port B only reads. Yosys
// maps it to Virtex-II RAMB16 blocks.
module rheo_ram #(
  parameter integer DW = 48,  // word width
  parameter integer AW = 10   // address bits (2^AW words)
) (
  input  wire          i_clk,
  // port A: read/write
  input  wire [AW-1:0] i_a_addr,
  input  wire          i_a_we,
  input  wire [DW-1:0] i_a_wdata,
  output wire [DW-1:0] o_a_rdata,
  // port B: read
  input  wire [AW-1:0] i_b_addr,
  output wire [DW-1:0] o_b_rdata
);
  reg [DW-1:0] mem_r [0:(1<<AW)-1];
  reg [DW-1:0] a_rdata_r, b_rdata_r;
  always @(posedge i_clk) begin
    if (i_a_we) mem_r[i_a_addr] <= i_a_wdata;
    a_rdata_r <= mem_r[i_a_addr];
  end
  always @(posedge i_clk) b_rdata_r <= mem_r[i_b_addr];
  assign o_a_rdata = a_rdata_r;
  assign o_b_rdata = b_rdata_r;
endmodule
`default_nettype wire
