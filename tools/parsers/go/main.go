// The spec-level dump (docs/CONFORMANCE.md) with the Go parser generated from motn.ksy.
//
//	spec-dump FIELDS.tsv FILE      (tools/parse go FILE runs this)
//
//	spec-dump FIELDS.tsv --walk N FILE   parse FILE and walk every entry's keys N times (tools/bench);
//	                                     prints {"keys": K, "seconds": least process CPU seconds of a walk}
//
// FIELDS.tsv maps the generated code's spec paths ("/types/keyframed_body/seq/7") to field
// names ("keyframed_body.check_block3_end"); tools/parsers/build.py writes it from motn.ksy
// and puts the generated package in ./motn beside this file in the build folder.
// One JSON line for the header, then one per entry; exit 0 when the dump was printed, 2 when
// FILE cannot be read.
package main

import (
	"bufio"
	"bytes"
	"errors"
	"fmt"
	"io"
	"os"
	"strconv"
	"strings"
	"syscall"

	"github.com/kaitai-io/kaitai_struct_go_runtime/kaitai"

	"motn-kaitai/tools/parsers/go/motn"
)

var kinds = []string{"keyframed", "sampled", "prop"}
var channels = []string{"pos", "rot"}
var axes = []string{"x", "y", "z"}
var fields = map[string]string{}

// jsonWriter writes JSON byte-identical to Python's json.dumps(separators=(",", ":"), ensure_ascii=True).
type jsonWriter struct {
	b     bytes.Buffer
	first bool
}

func (j *jsonWriter) key(k string) *jsonWriter {
	if !j.first {
		j.b.WriteByte(',')
	}
	j.first = false
	j.str(k)
	j.b.WriteByte(':')
	return j
}
func (j *jsonWriter) open() *jsonWriter     { j.b.WriteByte('{'); j.first = true; return j }
func (j *jsonWriter) close() *jsonWriter    { j.b.WriteByte('}'); j.first = false; return j }
func (j *jsonWriter) openArr() *jsonWriter  { j.b.WriteByte('['); j.first = true; return j }
func (j *jsonWriter) closeArr() *jsonWriter { j.b.WriteByte(']'); j.first = false; return j }
func (j *jsonWriter) item() *jsonWriter {
	if !j.first {
		j.b.WriteByte(',')
	}
	j.first = false
	return j
}
func (j *jsonWriter) num(v int64) *jsonWriter { j.b.WriteString(strconv.FormatInt(v, 10)); return j }
func (j *jsonWriter) nul() *jsonWriter        { j.b.WriteString("null"); return j }
func (j *jsonWriter) hex(b []byte) *jsonWriter {
	fmt.Fprintf(&j.b, "\"%x\"", b)
	return j
}
func (j *jsonWriter) str(s string) *jsonWriter {
	j.b.WriteByte('"')
	for _, c := range s {
		switch c {
		case '"':
			j.b.WriteString("\\\"")
		case '\\':
			j.b.WriteString("\\\\")
		case '\n':
			j.b.WriteString("\\n")
		case '\r':
			j.b.WriteString("\\r")
		case '\t':
			j.b.WriteString("\\t")
		case '\b':
			j.b.WriteString("\\b")
		case '\f':
			j.b.WriteString("\\f")
		default:
			if c < 0x20 || c > 0x7f {
				fmt.Fprintf(&j.b, "\\u%04x", c)
			} else {
				j.b.WriteRune(c)
			}
		}
	}
	j.b.WriteByte('"')
	return j
}

func nums[T int16 | uint16 | uint8 | int](j *jsonWriter, vs []T) *jsonWriter {
	j.openArr()
	for _, v := range vs {
		j.item().num(int64(v))
	}
	return j.closeArr()
}

type srcPathError interface{ SrcPath() string }

func errorName(err error) string {
	var sp srcPathError
	if errors.As(err, &sp) && sp.SrcPath() != "" {
		if name, ok := fields[sp.SrcPath()]; ok {
			return name
		}
		return sp.SrcPath()
	}
	var eos kaitai.EndOfStreamError
	if errors.Is(err, io.EOF) || errors.Is(err, io.ErrUnexpectedEOF) || errors.As(err, &eos) {
		return "(end of stream)"
	}
	if _, ok := err.(panicError); ok {
		return "(panic)"
	}
	return fmt.Sprintf("(%T)", err)
}

func recordHead(j *jsonWriter, frameInfo, rigInfo uint16) {
	kind := 0
	if rigInfo == 0xffff {
		kind = 2
	} else if rigInfo&0x8000 != 0 {
		kind = 1
	}
	j.key("kind").str(kinds[kind]).key("frame_info").num(int64(frameInfo)).key("rig_info").num(int64(rigInfo)).
		key("frame_count").num(int64(frameInfo & 0x7fff)).key("rig").num(int64(rigInfo & 0x7fff))
}

func keyframed(j *jsonWriter, body *motn.Motn_KeyframedBody) error {
	j.key("ofs_blocks").openArr().item().num(int64(body.OfsBlock2)).item().num(int64(body.OfsBlock3)).
		item().num(int64(body.OfsBlock4)).item().num(int64(body.OfsBlock5)).closeArr()
	j.key("tracks").openArr()
	for _, set := range body.Block1.ChannelSets {
		term, err := set.IsTerminator()
		if err != nil {
			return err
		}
		if term {
			continue
		}
		chans, err := set.Channels()
		if err != nil {
			return err
		}
		for _, ch := range chans {
			bone, err := ch.BoneId()
			if err != nil {
				return err
			}
			kind, err := ch.Channel()
			if err != nil {
				return err
			}
			axis, err := ch.Axis()
			if err != nil {
				return err
			}
			keys, err := ch.Keys()
			if err != nil {
				return err
			}
			j.item().open().key("bone_id").num(int64(bone)).key("channel").str(channels[kind]).
				key("axis").str(axes[axis]).key("keyframes").openArr()
			for _, k := range keys {
				frame, err := k.Frame()
				if err != nil {
					return err
				}
				code, err := k.Code()
				if err != nil {
					return err
				}
				j.item().open().key("frame").num(int64(frame)).key("flags").num(int64(code)).key("words")
				nums(j, k.Words).close()
			}
			j.closeArr().close()
		}
	}
	j.closeArr()
	return nil
}

func sampled(j *jsonWriter, body *motn.Motn_SampledBody) error {
	j.key("len_frame").num(int64(body.LenFrame)).key("mask_bones_0_31").num(int64(body.MaskBones031)).
		key("mask_bones_32_47").num(int64(body.MaskBones3247)).key("unknown_0c").num(int64(body.Unknown0c))
	j.key("frames").openArr()
	for _, f := range body.Frames {
		j.item().open().key("root_position")
		nums(j, f.RootPosition).key("root_rotation")
		nums(j, f.RootRotation).key("bones").openArr()
		for _, s := range f.Bones {
			mask, err := s.Mask()
			if err != nil {
				return err
			}
			present, err := mask.IsPresent()
			if err != nil {
				return err
			}
			if !present {
				continue
			}
			j.item().open().key("bone_id").num(int64(s.BoneId)).key("angles")
			nums(j, s.Angles).close()
		}
		j.closeArr().close()
	}
	j.closeArr()
	return nil
}

func prop(j *jsonWriter, body *motn.Motn_PropBody) error {
	j.key("unknown_04").num(int64(body.Unknown04)).key("unknown_06").num(int64(body.Unknown06)).
		key("num_nodes").num(int64(body.NumNodes)).key("unknown_0a").num(int64(body.Unknown0a))
	j.key("nodes").openArr()
	for k, node := range body.Nodes {
		arrays := body.Arrays[k]
		j.item().open().key("ofs_scales").num(int64(node.OfsScales)).key("scale")
		nums(j, node.Scale).key("rotation").openArr()
		for _, r := range node.Rotation {
			j.item().open().key("ofs_angles").num(int64(r.OfsAngles)).key("angle").num(int64(r.Angle)).close()
		}
		j.closeArr().key("position").openArr()
		for _, p := range node.Position {
			j.item().open().key("ofs_positions").num(int64(p.OfsPositions)).key("position").num(int64(p.Position)).close()
		}
		j.closeArr().key("scales")
		if node.OfsScales != 0 {
			nums(j, arrays.Scales)
		} else {
			j.nul()
		}
		j.key("angles").openArr()
		for _, a := range arrays.Angles {
			ofs, err := a.OfsAngles()
			if err != nil {
				return err
			}
			j.item()
			if ofs != 0 {
				nums(j, a.Samples)
			} else {
				j.nul()
			}
		}
		j.closeArr().close()
	}
	j.closeArr()
	return nil
}

// guarded runs fn, turning a panic of the generated code (an index out of range on hostile
// input, where other runtimes raise an exception) into an error.
func guarded(fn func() error) (err error) {
	defer func() {
		if p := recover(); p != nil {
			err = panicError{p}
		}
	}()
	return fn()
}

type panicError struct{ value any }

func (p panicError) Error() string { return fmt.Sprint(p.value) }

func recordBody(r *jsonWriter, entry *motn.Motn_Entry) error {
	rec, err := entry.Record()
	if err != nil {
		return err
	}
	recordHead(r, rec.FrameInfo, rec.RigInfo)
	kind, err := rec.Kind()
	if err != nil {
		return err
	}
	switch kind {
	case motn.Motn_RecordKind__Keyframed:
		return keyframed(r, rec.Body.(*motn.Motn_KeyframedBody))
	case motn.Motn_RecordKind__Sampled:
		return sampled(r, rec.Body.(*motn.Motn_SampledBody))
	default:
		return prop(r, rec.Body.(*motn.Motn_PropBody))
	}
}

func record(j *jsonWriter, entry *motn.Motn_Entry, data []byte) {
	r := &jsonWriter{}
	r.open()
	if err := guarded(func() error { return recordBody(r, entry) }); err != nil {
		// A record failing half-way leaves nothing of it in the line.
		r = &jsonWriter{}
		r.open()
		ofs, oerr := entry.OfsRecord()
		if oerr == nil && ofs >= 0 && ofs <= len(data)-4 {
			recordHead(r, uint16(data[ofs])|uint16(data[ofs+1])<<8, uint16(data[ofs+2])|uint16(data[ofs+3])<<8)
		} else {
			r.key("kind").nul().key("frame_info").nul().key("rig_info").nul().key("frame_count").nul().key("rig").nul()
		}
		r.key("error").str(errorName(err))
	}
	r.close()
	j.b.Write(r.b.Bytes())
}

func extraBody(x *jsonWriter, entry *motn.Motn_Entry) error {
	block, err := entry.Extra()
	if err != nil {
		return err
	}
	x.key("flags").num(int64(block.Flags)).key("unknown_04").num(int64(block.Unknown04)).
		key("unknown_08").num(int64(block.Unknown08)).key("commands").openArr()
	for _, c := range block.Commands {
		known, err := c.IsKnown()
		if err != nil {
			return err
		}
		x.item().open().key("opcode").num(int64(c.Opcode)).key("operands")
		if known {
			x.hex(c.Operands)
		} else {
			x.nul()
		}
		x.close()
	}
	x.closeArr().key("events")
	isList, err := block.Commands[len(block.Commands)-1].IsEventList()
	if err != nil {
		return err
	}
	if isList {
		x.openArr()
		for _, e := range block.Events {
			term, err := e.IsTerminator()
			if err != nil {
				return err
			}
			knownType, err := e.IsKnownType()
			if err != nil {
				return err
			}
			x.item().open().key("frame").num(int64(e.Frame)).key("event_type").num(int64(e.EventType)).
				key("param").num(int64(e.Param)).key("arg")
			if !term && knownType {
				x.hex(e.Arg)
			} else {
				x.nul()
			}
			x.close()
		}
		x.closeArr()
	} else {
		x.nul()
	}
	hasTail, err := block.HasTail()
	if err != nil {
		return err
	}
	x.key("tail")
	if hasTail {
		x.hex(block.Tail)
	} else {
		x.nul()
	}
	return nil
}

func extra(j *jsonWriter, entry *motn.Motn_Entry) {
	x := &jsonWriter{}
	x.open()
	if err := guarded(func() error { return extraBody(x, entry) }); err != nil {
		x = &jsonWriter{}
		x.open().key("error").str(errorName(err))
	}
	x.close()
	j.b.Write(x.b.Bytes())
}

func entryLine(entry *motn.Motn_Entry, data []byte) []byte {
	j := &jsonWriter{}
	j.open().key("index").num(int64(entry.Index))
	if name, err := entry.Name(); err != nil {
		j.key("name").nul().key("name_error").str(errorName(err))
	} else {
		j.key("name").str(name)
	}
	j.key("ofs_record_rel").num(int64(entry.OfsRecordRel)).key("ofs_extra").num(int64(entry.OfsExtra))
	j.key("record")
	record(j, entry, data)
	j.key("extra")
	extra(j, entry)
	j.close()
	return j.b.Bytes()
}

// walk touches every entry's keys (frame, code, words), or the per-frame words of sampled and
// prop records, and returns the number of keyframed keys.
func walk(data []byte) (int, error) {
	root := motn.NewMotn()
	if err := root.Read(kaitai.NewStream(bytes.NewReader(data)), nil, root); err != nil {
		return 0, err
	}
	entries, err := root.Entries()
	if err != nil {
		return 0, err
	}
	n, sink := 0, 0
	for _, entry := range entries {
		rec, err := entry.Record()
		if err != nil {
			return 0, err
		}
		switch body := rec.Body.(type) {
		case *motn.Motn_KeyframedBody:
			for _, set := range body.Block1.ChannelSets {
				chans, err := set.Channels()
				if err != nil {
					return 0, err
				}
				for _, ch := range chans {
					keys, err := ch.Keys()
					if err != nil {
						return 0, err
					}
					for _, k := range keys {
						frame, err := k.Frame()
						if err != nil {
							return 0, err
						}
						code, err := k.Code()
						if err != nil {
							return 0, err
						}
						sink += frame + code + len(k.Words)
						n++
					}
				}
			}
		case *motn.Motn_SampledBody:
			for _, f := range body.Frames {
				for _, b := range f.Bones {
					sink += len(b.Angles)
				}
			}
		case *motn.Motn_PropBody:
			for _, a := range body.Arrays {
				for _, x := range a.Angles {
					sink += len(x.Samples)
				}
			}
		}
	}
	if sink < 0 {
		return -1, nil
	}
	return n, nil
}

func cpuSeconds() float64 {
	var ru syscall.Rusage
	syscall.Getrusage(syscall.RUSAGE_SELF, &ru)
	return float64(ru.Utime.Nano()+ru.Stime.Nano()) / 1e9
}

func timedWalks(data []byte, repeat int) {
	best, keys := 1e300, 0
	for i := 0; i < repeat; i++ {
		t := cpuSeconds()
		n, err := walk(data)
		if err != nil {
			fmt.Fprintf(os.Stderr, "spec-dump: error: %v\n", err)
			os.Exit(2)
		}
		keys = n
		if d := cpuSeconds() - t; d < best {
			best = d
		}
	}
	fmt.Printf("{\"keys\": %d, \"seconds\": %g}\n", keys, best)
}

func main() {
	if len(os.Args) == 5 && os.Args[2] == "--walk" {
		data, err := os.ReadFile(os.Args[4])
		if err != nil {
			fmt.Fprintf(os.Stderr, "spec-dump: error: %v\n", err)
			os.Exit(2)
		}
		repeat, _ := strconv.Atoi(os.Args[3])
		timedWalks(data, repeat)
		return
	}
	if len(os.Args) != 3 {
		fmt.Fprintln(os.Stderr, "usage: spec-dump FIELDS.tsv FILE")
		os.Exit(2)
	}
	table, err := os.ReadFile(os.Args[1])
	if err != nil {
		fmt.Fprintf(os.Stderr, "spec-dump: error: %v\n", err)
		os.Exit(2)
	}
	for _, line := range strings.Split(string(table), "\n") {
		if path, name, ok := strings.Cut(line, "\t"); ok {
			fields[path] = name
		}
	}
	data, err := os.ReadFile(os.Args[2])
	if err != nil {
		fmt.Fprintf(os.Stderr, "spec-dump: error: cannot read %s: %v\n", os.Args[2], err)
		os.Exit(2)
	}
	out := bufio.NewWriterSize(os.Stdout, 1<<20)
	defer out.Flush()
	head := &jsonWriter{}
	head.open().key("format").str("motn-spec-dump").key("version").num(1).key("size").num(int64(len(data)))
	root := motn.NewMotn()
	var entries []*motn.Motn_Entry
	err = root.Read(kaitai.NewStream(bytes.NewReader(data)), nil, root)
	var numEntries int
	if err == nil {
		entries, err = root.Entries()
	}
	if err == nil {
		numEntries, err = root.Header.NumEntries()
	}
	if err != nil {
		head.key("error").str(errorName(err)).close()
		out.Write(head.b.Bytes())
		out.WriteByte('\n')
		return
	}
	h := root.Header
	head.key("header").open().key("ofs_sequence_table").num(int64(h.OfsSequenceTable)).
		key("ofs_name_table").num(int64(h.OfsNameTable)).key("ofs_data").num(int64(h.OfsData)).
		key("attributes").num(int64(h.Attributes)).key("len_file").num(int64(h.LenFile)).close()
	head.key("num_entries").num(int64(numEntries)).close()
	out.Write(head.b.Bytes())
	out.WriteByte('\n')
	for _, entry := range entries {
		out.Write(entryLine(entry, data))
		out.WriteByte('\n')
	}
}
