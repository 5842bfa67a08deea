#!/usr/bin/env python3
"""Writes the malformed vs_1_1 bytecode streams and D3DVSD declarations of the
bad-input catalogue (../../cases.json), each a few DWORDs spelled from the
documented token layouts (vs11/bytecode.hpp, vs11/vs_declaration.hpp).
The outputs are committed; this is their recipe: python3 make_cases.py"""
import struct

PARAM = 1 << 31
def typ(t): return ((t & 7) << 28) | ((t & 0x18) << 8)
TEMP, INPUT, CONST, ADDR, RAST = typ(0), typ(1), typ(2), typ(3), typ(4)
XYZW = 0xE4 << 16
def mask(m): return m << 16
VS11, END = 0xFFFE0101, 0x0000FFFF
MOV = 1
DPOS, SV0 = PARAM | RAST | mask(0xF), PARAM | INPUT | XYZW
GOOD = [VS11, MOV, DPOS, SV0]

def write(name, words, byteorder='<'):
    with open(name, 'wb') as f:
        f.write(struct.pack(byteorder + '%dI' % len(words), *words))

write('empty.vso', [])
write('big_endian.vso', GOOD + [END], '>')
write('vs_2_0.vso', [0xFFFE0200] + GOOD[1:] + [END])
write('pixel_shader.vso', [0xFFFF0101, END])
write('not_a_version.vso', [0x12345678, END])
write('truncated_instruction.vso', [VS11, MOV, DPOS])
write('no_end_token.vso', GOOD)
write('comment_past_end.vso', [VS11, 0xFFFE | (40 << 16), 1, 2, 3])
write('unknown_opcode.vso', [VS11, 0x42, DPOS, SV0, END])
write('instruction_reserved_bits.vso', [VS11, 0x00010001, DPOS, SV0, END])
write('parameter_for_instruction.vso', [VS11, SV0, END])
write('instruction_for_parameter.vso', [VS11, MOV, 0x00000002, SV0, END])
write('saturate.vso', [VS11, MOV, DPOS | (1 << 20), SV0, END])
write('source_modifier_abs.vso', [VS11, MOV, DPOS, SV0 | (11 << 24), END])
write('register_type_sampler.vso', [VS11, MOV, DPOS, PARAM | typ(10) | XYZW, END])
write('write_to_input.vso', [VS11, MOV, PARAM | INPUT | mask(0xF), SV0, END])
write('dcl_after_instruction.vso', GOOD + [31, PARAM, PARAM | INPUT | mask(0xF), END])
write('dcl_usage_14.vso', [VS11, 31, PARAM | 14, PARAM | INPUT | mask(0xF), MOV, DPOS, SV0, END])
write('data_after_end.vso', GOOD + [END, 0])
write('temp_r12.vso', [VS11, MOV, DPOS, PARAM | TEMP | XYZW | 12, END])
write('relative_destination.vso', [VS11, MOV, DPOS | (1 << 13), SV0, END])
with open('odd_size.vso', 'wb') as f:
    f.write(struct.pack('<2I', VS11, MOV) + b'\x00\x00')
# A DX9 stream (with a dcl) for a declaration: DX8 streams have none.
write('dcl_with_declaration.vso', [VS11, 31, PARAM | 0, PARAM | INPUT | mask(0xF), MOV, DPOS, SV0, END])

# D3DVSD declarations.
def STREAM(n): return (1 << 29) | n
def REG(r, t): return (2 << 29) | (t << 16) | r
DEND = 0xFFFFFFFF
write('good_position.vso', GOOD + [END])
write('decl_tessellator.decl', [STREAM(0), REG(0, 2), (3 << 29) | (1 << 28) | (3 << 16), DEND])
write('decl_no_end.decl', [STREAM(0), REG(0, 2)])
write('decl_reg_before_stream.decl', [REG(0, 2), DEND])
write('decl_bad_type.decl', [STREAM(0), REG(0, 9), DEND])
write('decl_const_past_end.decl', [STREAM(0), REG(0, 2), (4 << 29) | (2 << 25) | 10, 0, 0, 0, 0, DEND])
write('decl_missing_v0.decl', [STREAM(0), REG(3, 2), DEND])
