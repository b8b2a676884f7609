#!/usr/bin/env python3
"""Puts PNG images side by side: png_row.py OUT.png IN1.png IN2.png ...

Helper of make_figures.sh (no ImageMagick needed): reads 8-bit, non-interlaced grey, RGB
or RGBA PNGs (as f3d writes them), drops the alpha channel, pads shorter images with
white at the bottom and writes one RGB PNG.
"""
import struct
import sys
import zlib


def read_png(fn):
    """Returns width, height and the RGB rows of a PNG file."""
    data=open(fn,'rb').read(); assert data[:8]==b'\x89PNG\r\n\x1a\n'
    pos=8; idat=b''; 
    while pos<len(data):
        ln,=struct.unpack('>I',data[pos:pos+4]); typ=data[pos+4:pos+8]; body=data[pos+8:pos+8+ln]; pos+=12+ln
        if typ==b'IHDR': w,h,bd,ct,_,_,il=struct.unpack('>IIBBBBB',body)
        elif typ==b'IDAT': idat+=body
    assert bd==8 and il==0
    ch={2:3,6:4,0:1}[ct]; raw=zlib.decompress(idat); stride=w*ch
    rows=[]; prev=bytearray(stride); i=0
    for y in range(h):
        f=raw[i]; line=bytearray(raw[i+1:i+1+stride]); i+=1+stride
        if f==1:
            for x in range(ch,stride): line[x]=(line[x]+line[x-ch])&255
        elif f==2:
            for x in range(stride): line[x]=(line[x]+prev[x])&255
        elif f==3:
            for x in range(stride): line[x]=(line[x]+((line[x-ch] if x>=ch else 0)+prev[x])//2)&255
        elif f==4:
            for x in range(stride):
                a=line[x-ch] if x>=ch else 0; b=prev[x]; c=prev[x-ch] if x>=ch else 0
                p=a+b-c; pa=abs(p-a); pb=abs(p-b); pc=abs(p-c)
                line[x]=(line[x]+(a if pa<=pb and pa<=pc else (b if pb<=pc else c)))&255
        prev=line
        if ch==4: line=bytearray(b for k in range(0,stride,4) for b in line[k:k+3])
        elif ch==1: line=bytearray(b for v in line for b in (v,v,v))
        rows.append(bytes(line))
    return w,h,rows
def write_png(fn,w,h,rows):
    """Writes RGB rows as a PNG file."""
    raw=b''.join(b'\x00'+r for r in rows)
    def chunk(t,b): return struct.pack('>I',len(b))+t+b+struct.pack('>I',zlib.crc32(t+b)&0xffffffff)
    open(fn,'wb').write(b'\x89PNG\r\n\x1a\n'+chunk(b'IHDR',struct.pack('>IIBBBBB',w,h,8,2,0,0,0))+chunk(b'IDAT',zlib.compress(raw,9))+chunk(b'IEND',b''))
if len(sys.argv) < 3:
    sys.exit(__doc__)
out=sys.argv[1]; imgs=[read_png(f) for f in sys.argv[2:]]
h=max(i[1] for i in imgs); W=sum(i[0] for i in imgs)
rows=[]
for y in range(h):
    rows.append(b''.join(i[2][y] if y<i[1] else b'\xff'*(3*i[0]) for i in imgs))
write_png(out,W,h,rows)
