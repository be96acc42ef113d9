// fixtypes: make the Go code that kaitai-struct-compiler 0.11 generates from motn.ksy compile,
// by inserting integer conversions only (docs/CONFORMANCE.md, "Go").
//
//	go run ./fixtypes motn/motn.go
//
// The compiler's Go backend types every expression result as `int` but keeps the fields and
// parameters at their declared widths (uint8 ... uint32), types the temporary of a ternary
// after its first literal branch (`var tmp int8` for `_index == 0 ? 0 : ...`), and returns
// `nil` for an enum on error. Go has no implicit integer conversions, so the output does not
// compile (72 errors for motn.ksy, `go build -gcflags=-e`). This tool type-checks the file and, until it compiles:
//   - declares every ternary temporary `var tmpN <int type>` as int64 (no truncation);
//   - converts both operands of an integer binary operation whose types differ to int64;
//   - converts an integer argument, assigned value, returned value or appended element to
//     the integer type its place declares;
//   - returns 0 instead of nil where the result is an (integer) enum.
//
// Nothing else is changed; it prints how many edits of each kind it made.
package main

import (
	"bytes"
	"fmt"
	"go/ast"
	"go/format"
	"go/importer"
	"go/parser"
	"go/token"
	"go/types"
	"os"
	"regexp"
)

var untilLoop = regexp.MustCompile(`(?m)^(\s*)for i := 1; ?; i\+\+ \{$`)
var tempDecl = regexp.MustCompile(`(?m)^(\s*)var (tmp\d+) (u?int(?:8|16|32|64)?);?$`)

func isInt(t types.Type) bool {
	b, ok := t.Underlying().(*types.Basic)
	return ok && b.Info()&types.IsInteger != 0 && b.Info()&types.IsUntyped == 0
}

func conv(typ string, e ast.Expr) ast.Expr {
	return &ast.CallExpr{Fun: ast.NewIdent(typ), Args: []ast.Expr{&ast.ParenExpr{X: e}}}
}

type fixer struct {
	info   *types.Info
	counts map[string]int
}

func (f *fixer) typeOf(e ast.Expr) types.Type {
	if tv, ok := f.info.Types[e]; ok && tv.Type != nil {
		return tv.Type
	}
	return nil
}

// to converts e to the integer type want where e is an integer of another type.
func (f *fixer) to(want types.Type, e ast.Expr, what string) ast.Expr {
	if want == nil || !isInt(want) {
		return e
	}
	if id, ok := e.(*ast.Ident); ok && id.Name == "nil" {
		f.counts["nil enum result -> 0"]++
		return &ast.BasicLit{Kind: token.INT, Value: "0"}
	}
	got := f.typeOf(e)
	if got == nil || !isInt(got) || types.Identical(got, want) {
		return e
	}
	f.counts[what]++
	return conv(types.TypeString(want, func(*types.Package) string { return "" }), e)
}

func (f *fixer) visit(file *ast.File) {
	var results []*types.Tuple
	ast.Inspect(file, func(n ast.Node) bool {
		switch n := n.(type) {
		case *ast.FuncDecl:
			if obj, ok := f.info.Defs[n.Name].(*types.Func); ok {
				results = append(results[:0], obj.Type().(*types.Signature).Results())
			}
		case *ast.BinaryExpr:
			x, y := f.typeOf(n.X), f.typeOf(n.Y)
			if x != nil && y != nil && isInt(x) && isInt(y) && !types.Identical(x, y) &&
				n.Op != token.SHL && n.Op != token.SHR {
				n.X, n.Y = conv("int64", n.X), conv("int64", n.Y)
				f.counts["binary operands -> int64"]++
			}
		case *ast.CallExpr:
			if id, ok := n.Fun.(*ast.Ident); ok && id.Name == "append" && len(n.Args) == 2 && !n.Ellipsis.IsValid() {
				if s, ok := f.typeOf(n.Args[0]).(*types.Slice); ok {
					n.Args[1] = f.to(s.Elem(), n.Args[1], "appended element -> element type")
				}
			} else if sig, ok := f.typeOf(n.Fun).(*types.Signature); ok && !sig.Variadic() {
				for i, arg := range n.Args {
					if i < sig.Params().Len() {
						n.Args[i] = f.to(sig.Params().At(i).Type(), arg, "argument -> parameter type")
					}
				}
			}
		case *ast.AssignStmt:
			if n.Tok == token.ASSIGN && len(n.Lhs) == len(n.Rhs) {
				for i := range n.Rhs {
					n.Rhs[i] = f.to(f.typeOf(n.Lhs[i]), n.Rhs[i], "assigned value -> variable type")
				}
			}
		case *ast.ReturnStmt:
			if len(results) == 1 && results[0].Len() == len(n.Results) {
				for i := range n.Results {
					n.Results[i] = f.to(results[0].At(i).Type(), n.Results[i], "returned value -> result type")
				}
			}
		}
		return true
	})
}

func check(fset *token.FileSet, imp types.Importer, file *ast.File) (*types.Info, []error) {
	var errs []error
	conf := types.Config{Importer: imp, Error: func(err error) { errs = append(errs, err) }}
	info := &types.Info{Types: map[ast.Expr]types.TypeAndValue{}, Defs: map[*ast.Ident]types.Object{}}
	conf.Check("motn", fset, []*ast.File{file}, info)
	return info, errs
}

func main() {
	if len(os.Args) != 2 {
		fmt.Fprintln(os.Stderr, "usage: fixtypes FILE.go")
		os.Exit(2)
	}
	path := os.Args[1]
	src, err := os.ReadFile(path)
	if err != nil {
		fmt.Fprintln(os.Stderr, err)
		os.Exit(2)
	}
	counts := map[string]int{}
	counts["ternary temporaries -> int64"] = len(tempDecl.FindAll(src, -1))
	src = tempDecl.ReplaceAll(src, []byte("${1}var ${2} int64"))
	counts["repeat-until loops from _index 0"] = len(untilLoop.FindAll(src, -1))
	src = untilLoop.ReplaceAll(src, []byte("${1}for i := 0; ; i++ {"))
	var errs []error
	fset := token.NewFileSet()
	imp := importer.ForCompiler(fset, "source", nil) // one importer: it type-checks the runtime once
	for round := 0; round < 12; round++ {
		file, err := parser.ParseFile(fset, path, src, parser.ParseComments)
		if err != nil {
			fmt.Fprintln(os.Stderr, err)
			os.Exit(1)
		}
		var info *types.Info
		info, errs = check(fset, imp, file)
		if round == 0 {
			fmt.Printf("fixtypes: %d type errors in the compiler's output (after the temporaries)\n", len(errs))
		}
		if len(errs) == 0 {
			break
		}
		(&fixer{info: info, counts: counts}).visit(file)
		var buf bytes.Buffer
		if err := format.Node(&buf, fset, file); err != nil {
			fmt.Fprintln(os.Stderr, err)
			os.Exit(1)
		}
		src = buf.Bytes()
	}
	if len(errs) != 0 {
		for _, e := range errs {
			fmt.Fprintln(os.Stderr, e)
		}
		fmt.Fprintf(os.Stderr, "fixtypes: %d type errors left\n", len(errs))
		os.Exit(1)
	}
	for what, n := range counts {
		fmt.Printf("fixtypes: %4d %s\n", n, what)
	}
	if err := os.WriteFile(path, src, 0o644); err != nil {
		fmt.Fprintln(os.Stderr, err)
		os.Exit(1)
	}
}
